#include "core/banks/shared_trace.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/check.h"

namespace horde {
namespace {

constexpr std::int32_t kAbsent = -1;
// Stored values are renormalised when a column's scale leaves [2^-20, 2^20] (LazyTrace's range),
// which keeps ẽ² of every stored value well inside float range.
constexpr Real kScaleLow = Real(0x1p-20);
constexpr Real kScaleHigh = Real(0x1p20);

}  // namespace

SharedTrace::SharedTrace(std::size_t memory, std::size_t columns, const TraceParams& params, std::uint64_t report_age)
    : columns_(columns), params_(params), report_age_(report_age) {
  require_at_least_one("SharedTrace", "memory", static_cast<long long>(memory));
  require_at_least_one("SharedTrace", "columns", static_cast<long long>(columns));
  validate("SharedTrace", params);
  if (memory > static_cast<std::size_t>(INT32_MAX))
    throw InvalidParameter("SharedTrace: memory = " + std::to_string(memory) + ": expected at most 2^31-1");
  slot_.assign(memory, kAbsent);
  column_.assign(columns, Column{});
  for (Column& c : column_) c.dead_below = params.threshold;
  // Room for every column's full trace plus a large step of adds before the caps cut it back.
  const std::size_t room = std::min(memory, columns * params.cap + 8192);
  index_.reserve(room);
  stored_.reserve(room * columns);
  reported_.reserve(room);
  report_.reserve(room);
  scratch_.reserve(std::min(memory, params.cap + 8192));
  changes_.index.reserve(room);
  changes_.since.reserve(room);
  changes_.before.reserve(room * columns);
  changes_.after.reserve(room * columns);
  changes_.phi.reserve(room);
}

void SharedTrace::clear() noexcept {
  for (Index i : index_) slot_[i] = kAbsent;
  index_.clear();
  stored_.clear();
  reported_.clear();
  report_.clear();
  for (Column& c : column_) {
    c = Column{};
    c.dead_below = params_.threshold;
  }
}

Real SharedTrace::value_at(Index i, std::size_t k) const noexcept {
  const std::int32_t j = slot_[i];
  return j == kAbsent ? Real(0) : column_[k].scale * stored_[static_cast<std::size_t>(j) * columns_ + k];
}

void SharedTrace::report(std::size_t j) {
  if (reported_[j] == step_) return;  // already reported this step: its before-values are recorded
  report_[j] = static_cast<std::uint32_t>(changes_.size());
  changes_.index.push_back(index_[j]);
  changes_.since.push_back(reported_[j]);
  const Real* row = &stored_[j * columns_];
  changes_.before.insert(changes_.before.end(), row, row + columns_);
  reported_[j] = step_;
}

void SharedTrace::set(std::size_t j, std::size_t k, Real value) noexcept {
  Real& s = stored_[j * columns_ + k];
  column_[k].live += static_cast<std::size_t>(value != 0) - static_cast<std::size_t>(s != 0);
  s = value;
}

void SharedTrace::decay(const Real* factor) {
  const std::size_t K = columns_;
  // Scales first (LazyTrace::decay per column), so that every report of this step sees the
  // stored values after any renormalisation.
  bool renormalise = false;
  for (std::size_t k = 0; k < K; ++k) {
    Column& c = column_[k];
    c.renormalised = 1;
    c.restarted = factor[k] == 0 || c.live == 0;  // cleared, or nothing to scale: the scale restarts at 1
    if (c.restarted) {
      c.scale = c.inverse = 1;
      c.dead_below = params_.threshold;
      continue;
    }
    c.scale *= factor[k];
    if (c.scale < kScaleLow || c.scale > kScaleHigh) {
      c.renormalised = c.scale;
      c.scale = 1;
      renormalise = true;
    }
    c.inverse = 1 / c.scale;
    c.dead_below = params_.threshold * c.inverse;
  }
  if (renormalise) {
    for (std::size_t j = 0; j < index_.size(); ++j) {
      bool underflow = false;
      for (std::size_t k = 0; k < K; ++k) {
        Real& s = stored_[j * K + k];
        if (column_[k].renormalised == 1 || s == 0) continue;
        s *= column_[k].renormalised;
        if (s == 0) {  // underflow (threshold 0 only): the value is gone, as in the reference
          --column_[k].live;
          underflow = true;
        }
      }
      if (underflow) report(j);
    }
  }
  for (std::size_t k = 0; k < K; ++k) {
    if (factor[k] != 0 || column_[k].live == 0) continue;
    for (std::size_t j = 0; j < index_.size(); ++j)
      if (stored_[j * K + k] != 0) {
        report(j);
        set(j, k, 0);
      }
  }
}

void SharedTrace::drop_below_threshold() {
  if (params_.threshold == 0) return;
  const std::size_t K = columns_;
  for (std::size_t j = 0; j < index_.size(); ++j) {
    const Real* row = &stored_[j * K];
    for (std::size_t k = 0; k < K; ++k) {
      if (row[k] != 0 && std::abs(row[k]) < column_[k].dead_below) {
        report(j);
        set(j, k, 0);
      }
    }
  }
}

void SharedTrace::add(const SparseVector& phi, const Real* add) {
  const std::size_t K = columns_;
  const bool replacing = params_.kind == TraceKind::replacing;
  for (std::size_t p = 0; p < phi.size(); ++p) {
    const Index i = phi.index(p);
    const Real x = phi.value(p);
    std::int32_t pos = slot_[i];
    if (pos == kAbsent) {
      bool stores = false;  // an accumulating add of 0 stores nothing (a replacing 0 is a zero: not live)
      for (std::size_t k = 0; k < K; ++k) stores = stores || add[k] * x != 0;
      if (!stores) continue;
      pos = static_cast<std::int32_t>(index_.size());
      slot_[i] = pos;
      index_.push_back(i);
      stored_.resize(stored_.size() + K, Real(0));
      reported_.push_back(step_);  // reported now, with zero before-values: nothing pending
      report_.push_back(static_cast<std::uint32_t>(changes_.size()));
      changes_.index.push_back(i);
      changes_.since.push_back(step_);
      changes_.before.resize(changes_.before.size() + K, Real(0));
    }
    const auto j = static_cast<std::size_t>(pos);
    for (std::size_t k = 0; k < K; ++k) {
      const Real value = add[k] * x;
      if (value == 0 && !replacing) continue;  // e += 0
      const Real delta = value * column_[k].inverse;
      const Real old = stored_[j * K + k];
      report(j);
      set(j, k, (old == 0 || replacing) ? delta : old + delta);
    }
  }
}

void SharedTrace::enforce_cap(std::size_t k) {
  const std::size_t K = columns_;
  const std::size_t excess = column_[k].live - params_.cap;
  scratch_.clear();
  for (std::size_t j = 0; j < index_.size(); ++j) {
    const Real s = stored_[j * K + k];
    if (s != 0) scratch_.emplace_back(std::abs(s), index_[j]);
  }
  // Drop order (LazyTrace's): smaller magnitude first; on equal magnitudes the higher index goes.
  auto drops_first = [](const std::pair<Real, Index>& a, const std::pair<Real, Index>& b) {
    return a.first < b.first || (a.first == b.first && a.second > b.second);
  };
  std::nth_element(scratch_.begin(), scratch_.begin() + static_cast<std::ptrdiff_t>(excess - 1), scratch_.end(),
                   drops_first);
  for (std::size_t n = 0; n < excess; ++n) {
    const auto j = static_cast<std::size_t>(slot_[scratch_[n].second]);
    report(j);
    set(j, k, 0);
  }
  evictions_ += excess;
}

void SharedTrace::report_old_entries() {
  if (report_age_ == 0 || step_ < report_age_) return;
  const std::uint64_t oldest = step_ - report_age_;
  for (std::size_t j = 0; j < index_.size(); ++j)
    if (reported_[j] <= oldest) report(j);
}

void SharedTrace::finish_reports(const SparseVector& phi) {
  const std::size_t K = columns_;
  changes_.phi.assign(changes_.size(), Real(0));
  changes_.covered.assign(phi.size(), 0);
  for (std::size_t p = 0; p < phi.size(); ++p) {
    const std::int32_t j = slot_[phi.index(p)];
    if (j == kAbsent || reported_[static_cast<std::size_t>(j)] != step_) continue;
    changes_.phi[report_[static_cast<std::size_t>(j)]] += phi.value(p);
    changes_.covered[p] = 1;
  }
  changes_.after.resize(changes_.size() * K);
  for (std::size_t r = 0; r < changes_.size(); ++r) {
    const auto j = static_cast<std::size_t>(slot_[changes_.index[r]]);
    const Real* row = &stored_[j * K];
    std::copy_n(row, K, &changes_.after[r * K]);
    if (std::all_of(row, row + K, [](Real s) { return s == 0; })) remove_at(j);
  }
}

void SharedTrace::remove_at(std::size_t j) noexcept {
  const std::size_t K = columns_;
  slot_[index_[j]] = kAbsent;
  const std::size_t last = index_.size() - 1;
  if (j != last) {
    index_[j] = index_[last];
    reported_[j] = reported_[last];
    report_[j] = report_[last];
    std::copy_n(&stored_[last * K], K, &stored_[j * K]);
    slot_[index_[j]] = static_cast<std::int32_t>(j);
  }
  index_.pop_back();
  reported_.pop_back();
  report_.pop_back();
  stored_.resize(index_.size() * K);
}

void SharedTrace::decay_and_add(const Real* factor, const SparseVector& phi, const Real* add_scale) {
  ++step_;
  changes_.index.clear();
  changes_.since.clear();
  changes_.before.clear();
  changes_.after.clear();
  changes_.phi.clear();
  decay(factor);
  drop_below_threshold();
  add(phi, add_scale);
  for (std::size_t k = 0; k < columns_; ++k)
    if (column_[k].live > params_.cap) enforce_cap(k);
  report_old_entries();
  finish_reports(phi);
}

}  // namespace horde
