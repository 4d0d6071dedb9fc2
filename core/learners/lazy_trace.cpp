#include "core/learners/lazy_trace.h"

#include <algorithm>
#include <cstdint>
#include <string>

#include "core/check.h"

namespace horde {

LazyTrace::LazyTrace(std::size_t memory, const TraceParams& params) : params_(params) {
  validate("LazyTrace", params);
  require_at_least_one("LazyTrace", "memory", static_cast<long long>(memory));
  if (memory > static_cast<std::size_t>(INT32_MAX) / 2)
    throw InvalidParameter("LazyTrace: memory = " + std::to_string(memory) + ": expected below 2^30");
  slot_.assign(memory, kAbsent);
  // Room for a full trace plus a large step of new entries; beyond it vectors grow (rarely).
  const std::size_t room = std::min(memory, params.cap + 8192);
  index_.reserve(room);
  stored_.reserve(room);
  mark_.reserve(room);
  touched_.reserve(room);
  grow_staging(room);  // sized once; staged_count_ says how many are in use
  staged_bin_.reserve(room);
  candidates_.reserve(room);
  doomed_.reserve(room);
  merged_.reserve(room);
  scan_positions_.resize(2 * room + 32);  // scan_stored's two lists with their vector slack
  sub_bins_.assign(kSubBins, 0);
  dead_below_ = params_.threshold;
}

void LazyTrace::clear_storage() noexcept {
  if (!index_.empty()) histogram_.clear();
  for (Index i : index_) slot_[i] = kAbsent;
  for (std::size_t k = 0; k < staged_count_; ++k) slot_[staged_index_[k]] = kAbsent;
  index_.clear();
  stored_.clear();
  mark_.clear();
  touched_.clear();
  staged_count_ = 0;
  restart_scale_and_sum();
}


void LazyTrace::grow_staging(std::size_t room) {
  const std::size_t size = std::max(room, 2 * staged_index_.size());
  staged_index_.resize(size);
  staged_value_.resize(size);
}

void LazyTrace::insert_staged(std::size_t k) {
  const Index i = staged_index_[k];
  slot_[i] = static_cast<std::int32_t>(index_.size());
  index_.push_back(i);
  stored_.push_back(staged_value_[k]);
  mark_.push_back(accumulated_);  // settle() notes the mark
  touched_.push_back(step_);
}


void LazyTrace::remove_at(std::size_t position) noexcept {
  count(bin_of(stored_[position]), -1);
  slot_[index_[position]] = kAbsent;
  const std::size_t last = index_.size() - 1;
  if (position != last) {
    index_[position] = index_[last];
    stored_[position] = stored_[last];
    mark_[position] = mark_[last];
    touched_[position] = touched_[last];
    slot_[index_[position]] = static_cast<std::int32_t>(position);
  }
  index_.pop_back();
  stored_.pop_back();
  mark_.pop_back();
  touched_.pop_back();
}

Real LazyTrace::dot(const Real* weights) const noexcept {
  Real sum = 0;
  for (std::size_t k = 0; k < index_.size(); ++k) sum += weights[index_[k]] * stored_[k];
  return scale_ * sum;
}


}  // namespace horde
