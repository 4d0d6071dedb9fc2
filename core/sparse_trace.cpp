#include "core/sparse_trace.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/check.h"

namespace horde {

SparseTrace::SparseTrace(std::size_t memory, std::size_t cap, Real threshold, TraceKind kind)
    : cap_(cap), threshold_(threshold), kind_(kind) {
  require_at_least_one("SparseTrace", "memory", static_cast<long long>(memory));
  require_at_least_one("SparseTrace", "cap", static_cast<long long>(cap));
  require_non_negative("SparseTrace", "threshold", threshold);
  if (memory > static_cast<std::size_t>(INT32_MAX))
    throw InvalidParameter("SparseTrace: memory = " + std::to_string(memory) + ": expected at most 2^31-1");
  slot_.assign(memory, kAbsent);
  // Room for a full trace plus one large feature vector before the cap cuts it back.
  const std::size_t room = std::min(memory, cap + 8192);
  index_.reserve(room);
  value_.reserve(room);
  scratch_.reserve(room);
}

void SparseTrace::clear() noexcept {
  for (Index i : index_) slot_[i] = kAbsent;
  index_.clear();
  value_.clear();
}

void SparseTrace::scale(Real factor) noexcept {
  if (factor == Real(0)) {
    clear();
    return;
  }
  std::size_t k = 0;
  while (k < index_.size()) {
    value_[k] *= factor;
    if (std::abs(value_[k]) < threshold_) {
      remove_at(k);  // the last entry moves into k: look at k again
    } else {
      ++k;
    }
  }
}

void SparseTrace::insert_or_update(Index i, Real v) {
  const std::int32_t pos = slot_[i];
  if (pos == kAbsent) {
    slot_[i] = static_cast<std::int32_t>(index_.size());
    index_.push_back(i);
    value_.push_back(v);
  } else if (kind_ == TraceKind::accumulating) {
    value_[pos] += v;
  } else {
    value_[pos] = v;
  }
}

void SparseTrace::add(const SparseVector& phi, Real c) {
  for (std::size_t k = 0; k < phi.size(); ++k) insert_or_update(phi.index(k), c * phi.value(k));
  if (index_.size() > cap_) enforce_cap();
}

void SparseTrace::add_entry(Index i, Real v) {
  insert_or_update(i, v);
  if (index_.size() > cap_) enforce_cap();
}

void SparseTrace::scale_and_add(Real factor, const SparseVector& phi, Real c) {
  scale(factor);
  add(phi, c);
}

Real SparseTrace::dot(const Real* weights) const noexcept {
  Real sum = 0;
  for (std::size_t k = 0; k < index_.size(); ++k) sum += weights[index_[k]] * value_[k];
  return sum;
}

void SparseTrace::add_scaled_to(Real scale, Real* weights) const noexcept {
  for (std::size_t k = 0; k < index_.size(); ++k) weights[index_[k]] += scale * value_[k];
}

Real SparseTrace::value_at(Index i) const noexcept {
  const std::int32_t pos = slot_[i];
  return pos == kAbsent ? Real(0) : value_[pos];
}

void SparseTrace::remove_at(std::size_t position) {
  slot_[index_[position]] = kAbsent;
  const std::size_t last = index_.size() - 1;
  if (position != last) {
    index_[position] = index_[last];
    value_[position] = value_[last];
    slot_[index_[position]] = static_cast<std::int32_t>(position);
  }
  index_.pop_back();
  value_.pop_back();
}

void SparseTrace::enforce_cap() {
  // Order by decreasing magnitude, ties by index, so the kept set is deterministic.
  scratch_.clear();
  for (std::size_t k = 0; k < index_.size(); ++k) scratch_.emplace_back(std::abs(value_[k]), index_[k]);
  auto larger = [](const std::pair<Real, Index>& a, const std::pair<Real, Index>& b) {
    return a.first > b.first || (a.first == b.first && a.second < b.second);
  };
  std::nth_element(scratch_.begin(), scratch_.begin() + static_cast<std::ptrdiff_t>(cap_), scratch_.end(), larger);
  for (std::size_t k = cap_; k < scratch_.size(); ++k) remove_at(static_cast<std::size_t>(slot_[scratch_[k].second]));
  evictions_ += scratch_.size() - cap_;
}

}  // namespace horde
