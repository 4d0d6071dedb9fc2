#include "core/features/collision_counter.h"

#include <algorithm>

namespace horde {

CollisionCounter::CollisionCounter(Index slots) : owner_(slots, 0), occupied_(slots, 0) {}

void CollisionCounter::record(Index slot, std::uint64_t key) {
  if (!occupied_[slot]) {
    occupied_[slot] = 1;
    owner_[slot] = key;
    ++occupied_count_;
    return;
  }
  // A key always hashes to the same slot, so it is either this slot's owner or a collider.
  if (owner_[slot] != key) colliders_.insert(key);
}

void CollisionCounter::reset() noexcept {
  std::fill(owner_.begin(), owner_.end(), 0);
  std::fill(occupied_.begin(), occupied_.end(), 0);
  colliders_.clear();
  occupied_count_ = 0;
}

}  // namespace horde
