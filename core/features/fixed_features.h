// An explicit feature vector per state, for small known problems (Baird's counterexample:
// 7 states x 8 features) and tests: state s's row, with its zeros left out.
#pragma once

#include <cstddef>
#include <vector>

#include "core/real.h"
#include "core/sparse_vector.h"

namespace horde {

class FixedFeatures {
 public:
  // rows[s] is state s's dense feature vector. InvalidParameter unless there is at least one
  // row, every row has the same length >= 1 and every value is finite.
  explicit FixedFeatures(const std::vector<std::vector<double>>& rows);

  // out = the non-zero entries of state's row, index ascending (capacity >= active_count(),
  // std::length_error otherwise); std::out_of_range if state >= states().
  void encode(std::size_t state, SparseVector& out) const;
  SparseVector make_output() const;  // an empty SparseVector of capacity active_count()
  double value(std::size_t state, Index k) const;  // entry k of state's row (0 where left out)

  std::size_t states() const noexcept { return row_begin_.size() - 1; }  // number of rows
  Index memory() const noexcept { return memory_; }                      // row length
  std::size_t active_count() const noexcept { return active_count_; }   // most non-zeros in one row

 private:
  void check_state(std::size_t state, const char* where) const;  // std::out_of_range past the last row

  std::vector<std::size_t> row_begin_;  // row s's entries are [row_begin_[s], row_begin_[s+1])
  std::vector<Index> index_;            // non-zero positions, row after row
  std::vector<Real> value_;             // their values
  Index memory_ = 0;                    // row length
  std::size_t active_count_ = 0;        // most non-zeros in one row
};

}  // namespace horde
