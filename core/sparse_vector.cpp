#include "core/sparse_vector.h"

#include <cstring>
#include <stdexcept>
#include <string>

namespace horde {

SparseVector::SparseVector(std::size_t capacity) : index_(capacity), value_(capacity) {}

void SparseVector::throw_full() const {
  throw std::length_error("SparseVector::push: capacity " + std::to_string(index_.size()) + " exceeded");
}

bool SparseVector::same_entries(const SparseVector& other) const noexcept {
  // Bitwise, so that a value that differs in any way (even -0 against 0, or another NaN) differs.
  return size_ == other.size_ && std::memcmp(index_.data(), other.index_.data(), size_ * sizeof(Index)) == 0 &&
         std::memcmp(value_.data(), other.value_.data(), size_ * sizeof(Real)) == 0;
}

void SparseVector::copy_from(const SparseVector& other) {
  if (other.size_ > capacity())
    throw std::length_error("SparseVector::copy_from: " + std::to_string(other.size_) +
                            " entries do not fit capacity " + std::to_string(capacity()));
  for (std::size_t k = 0; k < other.size_; ++k) {
    index_[k] = other.index_[k];
    value_[k] = other.value_[k];
  }
  size_ = other.size_;
  max_index_ = other.max_index_;
}

Real SparseVector::dot(const Real* weights) const noexcept {
  Real sum = 0;
  for (std::size_t k = 0; k < size_; ++k) sum += weights[index_[k]] * value_[k];
  return sum;
}

void SparseVector::add_scaled_to(Real scale, Real* weights) const noexcept {
  for (std::size_t k = 0; k < size_; ++k) weights[index_[k]] += scale * value_[k];
}

Real SparseVector::squared_norm() const noexcept {
  Real sum = 0;
  for (std::size_t k = 0; k < size_; ++k) sum += value_[k] * value_[k];
  return sum;
}

}  // namespace horde
