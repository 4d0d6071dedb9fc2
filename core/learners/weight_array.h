// A learner's weight vector (θ, w or an actor's u), owned or shared. Parameter sharing
// (soccer/role_series.h) lets several learners of the same shape update one vector: each
// keeps its own trace and bookkeeping, and share() points its weights at another's. Reads
// and writes go through data() and operator[] as with a fixed-size std::vector<Real>, so the
// learners' loops are the same whether the weights are shared or not.
// Copies: a copy of an owned array owns a copy of its values; a copy of a shared one shares
// the same vector. The vector lives as long as any array that uses it.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/real.h"

namespace horde {

class WeightArray {
 public:
  WeightArray() = default;
  explicit WeightArray(std::size_t size)  // size weights, all zero, owned
      : store_(std::make_shared<std::vector<Real>>(size, Real(0))), data_(store_->data()), size_(size) {}
  WeightArray(const WeightArray& other)
      : store_(other.shared_ || !other.store_ ? other.store_ : std::make_shared<std::vector<Real>>(*other.store_)),
        data_(store_ ? store_->data() : nullptr),
        size_(other.size_),
        shared_(other.shared_) {}
  WeightArray& operator=(const WeightArray& other) {
    if (this != &other) *this = WeightArray(other);
    return *this;
  }
  WeightArray(WeightArray&&) noexcept = default;  // the vector stays where it is: data_ stays valid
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
  // True when both use the same vector (the same learner, or one shares the other's weights).
  bool same_storage(const WeightArray& other) const noexcept { return store_ == other.store_; }

  Real* data() const noexcept { return data_; }
  std::size_t size() const noexcept { return size_; }
  Real& operator[](std::size_t i) const noexcept { return data_[i]; }
  Real* begin() const noexcept { return data_; }
  Real* end() const noexcept { return data_ + size_; }
  operator std::span<const Real>() const noexcept { return {data_, size_}; }
  std::vector<Real>& values() const noexcept { return *store_; }  // the vector itself (checkpoints)

 private:
  std::shared_ptr<std::vector<Real>> store_;  // the weights (shared with the owner after share())
  Real* data_ = nullptr;                       // store_->data(), kept for the loops
  std::size_t size_ = 0;                       // weights
  bool shared_ = false;                        // share() was called: copies share too
};

}  // namespace horde
