#include "core/banks/shared_trace.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/check.h"

namespace horde {

SharedTrace::SharedTrace(std::size_t memory, std::size_t columns, const TraceParams& params)
    : columns_(columns), params_(params) {
  require_at_least_one("SharedTrace", "memory", static_cast<long long>(memory));
  require_at_least_one("SharedTrace", "columns", static_cast<long long>(columns));
  validate("SharedTrace", params);
  if (memory > static_cast<std::size_t>(INT32_MAX))
    throw InvalidParameter("SharedTrace: memory = " + std::to_string(memory) + ": expected at most 2^31-1");
  slot_.assign(memory, kAbsent);
  const std::size_t room = std::min(memory, params.cap + 8192);
  index_.reserve(room);
  value_.reserve(room * columns);
  scratch_.reserve(room);
}

void SharedTrace::clear() noexcept {
  for (Index i : index_) slot_[i] = kAbsent;
  index_.clear();
  value_.clear();
}

Real SharedTrace::row_magnitude(std::size_t j) const noexcept {
  const Real* row = &value_[j * columns_];
  Real m = 0;
  for (std::size_t k = 0; k < columns_; ++k) m = std::max(m, std::abs(row[k]));
  return m;
}

void SharedTrace::remove_at(std::size_t j) noexcept {
  slot_[index_[j]] = kAbsent;
  const std::size_t last = index_.size() - 1;
  if (j != last) {
    index_[j] = index_[last];
    std::copy_n(&value_[last * columns_], columns_, &value_[j * columns_]);
    slot_[index_[j]] = static_cast<std::int32_t>(j);
  }
  index_.pop_back();
  value_.resize(index_.size() * columns_);
}

void SharedTrace::decay_and_add(const Real* decay, const SparseVector& phi, const Real* add) {
  const std::size_t K = columns_;
  bool all_zero = true;
  for (std::size_t k = 0; k < K; ++k) all_zero = all_zero && decay[k] == Real(0);
  if (all_zero) {
    clear();
  } else {
    std::size_t j = 0;
    while (j < index_.size()) {
      Real* row = &value_[j * K];
      for (std::size_t k = 0; k < K; ++k) row[k] *= decay[k];
      if (row_magnitude(j) < params_.threshold) {
        remove_at(j);  // the last entry moved into j: look at j again
      } else {
        ++j;
      }
    }
  }
  const bool replacing = params_.kind == TraceKind::replacing;
  for (std::size_t p = 0; p < phi.size(); ++p) {
    const Index i = phi.index(p);
    std::int32_t pos = slot_[i];
    if (pos == kAbsent) {
      pos = static_cast<std::int32_t>(index_.size());
      slot_[i] = pos;
      index_.push_back(i);
      value_.resize(value_.size() + K, Real(0));
    }
    Real* row = &value_[static_cast<std::size_t>(pos) * K];
    const Real x = phi.value(p);
    for (std::size_t k = 0; k < K; ++k) row[k] = replacing ? add[k] * x : row[k] + add[k] * x;
  }
  if (index_.size() > params_.cap) enforce_cap();
}

Real SharedTrace::value_at(Index i, std::size_t k) const noexcept {
  const std::int32_t pos = slot_[i];
  return pos == kAbsent ? Real(0) : value_[static_cast<std::size_t>(pos) * columns_ + k];
}

void SharedTrace::enforce_cap() {
  // Same order as SparseTrace: decreasing magnitude, ties by the lower index.
  scratch_.clear();
  for (std::size_t j = 0; j < index_.size(); ++j) scratch_.emplace_back(row_magnitude(j), index_[j]);
  auto larger = [](const std::pair<Real, Index>& a, const std::pair<Real, Index>& b) {
    return a.first > b.first || (a.first == b.first && a.second < b.second);
  };
  const auto cut = scratch_.begin() + static_cast<std::ptrdiff_t>(params_.cap);
  std::nth_element(scratch_.begin(), cut, scratch_.end(), larger);
  for (auto it = cut; it != scratch_.end(); ++it) remove_at(static_cast<std::size_t>(slot_[it->second]));
  evictions_ += scratch_.size() - params_.cap;
}

}  // namespace horde
