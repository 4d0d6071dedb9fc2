// A sparse feature vector of fixed capacity: (index, value) pairs, no allocation after
// construction. Binary tile-coded features store value 1; dense features (Baird's) store
// every index with its value, so one code path serves both.
#pragma once

#include <cstddef>
#include <vector>

#include "core/real.h"

namespace horde {

class SparseVector {
 public:
  explicit SparseVector(std::size_t capacity = 0);  // capacity: most entries it will hold

  void clear() noexcept {                              // no entries; keeps the capacity
    size_ = 0;
    max_index_ = 0;
  }
  // Appends; throws std::length_error past capacity. Inline: tile coding calls it per tile.
  void push(Index index, Real value = Real(1)) {
    if (size_ == index_.size()) throw_full();
    index_[size_] = index;
    value_[size_] = value;
    ++size_;
    max_index_ = index > max_index_ ? index : max_index_;
  }
  void copy_from(const SparseVector& other);           // same entries; throws if other is larger than capacity
  bool same_entries(const SparseVector& other) const noexcept;  // the same (index, value) pairs in order, bit for bit

  std::size_t size() const noexcept { return size_; }          // number of stored entries
  std::size_t capacity() const noexcept { return index_.size(); }
  bool empty() const noexcept { return size_ == 0; }
  Index index(std::size_t k) const noexcept { return index_[k]; }  // k-th stored index
  Real value(std::size_t k) const noexcept { return value_[k]; }   // k-th stored value
  const Index* indices() const noexcept { return index_.data(); }
  const Real* values() const noexcept { return value_.data(); }
  // Largest stored index (0 when empty), kept by push(): the learners' bounds checks cost O(1).
  Index max_index() const noexcept { return max_index_; }

  Real dot(const Real* weights) const noexcept;                    // sum_k weights[index_k] * value_k
  void add_scaled_to(Real scale, Real* weights) const noexcept;    // weights[index_k] += scale * value_k
  Real squared_norm() const noexcept;                              // sum_k value_k^2

 private:
  [[noreturn]] void throw_full() const;  // the capacity error, out of line
  std::vector<Index> index_;  // capacity-sized; the first size_ entries are live
  std::vector<Real> value_;   // values aligned with index_
  std::size_t size_ = 0;      // live entries
  Index max_index_ = 0;       // largest live index (0 when empty)
};

}  // namespace horde
