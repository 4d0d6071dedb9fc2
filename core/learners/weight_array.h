// A learner's weight vector (θ, w or an actor's u), owned or shared. Parameter sharing
// (soccer/role_series.h) lets several learners of the same shape update one vector: each
// keeps its own trace and bookkeeping, and share() points its weights at another's. Reads
// and writes go through data() and operator[] as with a fixed-size array, so the learners'
// loops are the same whether the weights are shared or not.
// The values live in a ZeroedArray (core/banks/zeroed_array.h): zero from the start, and only
// the pages that are written become resident, so the weights a sharing learner gives up at
// share() never cost memory, and untouched rows of a large hashed weight vector cost none.
// Copies: a copy of an owned array owns a copy of its values; a copy of a shared one shares
// the same values. The values live as long as any array that uses them.
#pragma once

#include <algorithm>
#include <cstddef>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>

#include "core/banks/zeroed_array.h"
#include "core/real.h"

namespace horde {

class WeightArray {
 public:
  WeightArray() = default;
  explicit WeightArray(std::size_t size)  // size weights, all zero, owned
      : store_(std::make_shared<ZeroedArray<Real>>(size)), data_(store_->data()), size_(size) {}
  WeightArray(const WeightArray& other) : size_(other.size_), shared_(other.shared_) {
    if (other.shared_ || !other.store_) {
      store_ = other.store_;
    } else {
      store_ = std::make_shared<ZeroedArray<Real>>(other.size_);
      std::copy(other.begin(), other.end(), store_->data());
    }
    data_ = store_ ? store_->data() : nullptr;
  }
  WeightArray& operator=(const WeightArray& other) {
    if (this != &other) *this = WeightArray(other);
    return *this;
  }
  WeightArray(WeightArray&&) noexcept = default;  // the values stay where they are: data_ stays valid
  WeightArray& operator=(WeightArray&&) noexcept = default;

  // From now on these weights are owner's (same size, else std::invalid_argument); the values
  // this array held are released.
  void share(const WeightArray& owner) {
    if (owner.size_ != size_)
      throw std::invalid_argument("WeightArray::share: " + std::to_string(size_) + " weights cannot use a vector of " +
                                  std::to_string(owner.size_));
    store_ = owner.store_;
    data_ = store_ ? store_->data() : nullptr;
    shared_ = true;
  }
  bool shared() const noexcept { return shared_; }  // share() was called

  Real* data() const noexcept { return data_; }
  std::size_t size() const noexcept { return size_; }
  Real& operator[](std::size_t i) const noexcept { return data_[i]; }
  Real* begin() const noexcept { return data_; }
  Real* end() const noexcept { return data_ + size_; }
  operator std::span<const Real>() const noexcept { return {data_, size_}; }
  std::span<Real> values() const noexcept { return {data_, size_}; }  // every weight (checkpoints)

 private:
  std::shared_ptr<ZeroedArray<Real>> store_;  // the weights (shared with the owner after share())
  Real* data_ = nullptr;                       // store_->data(), kept for the loops
  std::size_t size_ = 0;                       // weights
  bool shared_ = false;                        // share() was called: copies share too
};

}  // namespace horde
