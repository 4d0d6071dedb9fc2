#include "core/features/fixed_features.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/check.h"

namespace horde {

FixedFeatures::FixedFeatures(const std::vector<std::vector<double>>& rows) {
  if (rows.empty()) throw InvalidParameter("FixedFeatures: rows.size() = 0: expected at least one state");
  if (rows[0].empty()) throw InvalidParameter("FixedFeatures: rows[0].size() = 0: expected at least one feature");
  memory_ = static_cast<Index>(rows[0].size());
  row_begin_.push_back(0);
  for (std::size_t s = 0; s < rows.size(); ++s) {
    if (rows[s].size() != memory_)
      throw InvalidParameter("FixedFeatures: rows[" + std::to_string(s) + "].size() = " + std::to_string(rows[s].size()) +
                             ": expected " + std::to_string(memory_) + " (the length of rows[0])");
    for (Index k = 0; k < memory_; ++k) {
      const double x = rows[s][k];
      if (!std::isfinite(x)) {
        std::ostringstream msg;
        msg << "FixedFeatures: rows[" << s << "][" << k << "] = " << x << ": expected a finite value";
        throw InvalidParameter(msg.str());
      }
      if (x == 0) continue;
      index_.push_back(k);
      value_.push_back(static_cast<Real>(x));
    }
    row_begin_.push_back(index_.size());
    active_count_ = std::max(active_count_, row_begin_[s + 1] - row_begin_[s]);
  }
}

void FixedFeatures::check_state(std::size_t state, const char* where) const {
  if (state >= states())
    throw std::out_of_range(std::string(where) + ": state " + std::to_string(state) +
                            " is not below states = " + std::to_string(states()));
}

void FixedFeatures::encode(std::size_t state, SparseVector& out) const {
  check_state(state, "FixedFeatures::encode");
  const std::size_t begin = row_begin_[state], end = row_begin_[state + 1];
  if (out.capacity() < end - begin)
    throw std::length_error("FixedFeatures::encode: output capacity " + std::to_string(out.capacity()) +
                            " is below the " + std::to_string(end - begin) + " non-zero features of state " +
                            std::to_string(state));
  out.clear();
  for (std::size_t j = begin; j < end; ++j) out.push(index_[j], value_[j]);
}

SparseVector FixedFeatures::make_output() const { return SparseVector(active_count_); }

double FixedFeatures::value(std::size_t state, Index k) const {
  check_state(state, "FixedFeatures::value");
  const auto first = index_.begin() + static_cast<std::ptrdiff_t>(row_begin_[state]);
  const auto last = index_.begin() + static_cast<std::ptrdiff_t>(row_begin_[state + 1]);
  const auto it = std::lower_bound(first, last, k);
  return (it != last && *it == k) ? static_cast<double>(value_[static_cast<std::size_t>(it - index_.begin())]) : 0.0;
}

}  // namespace horde
