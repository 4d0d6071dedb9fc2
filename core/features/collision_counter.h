// Counts hashing collisions of a tile coder: the first key to land in a slot owns it; every
// other distinct key that later lands in an owned slot is one collision. A diagnostic that
// costs 9 bytes per slot, so tile coders keep one only when asked (count_collisions).
#pragma once

#include <cstdint>
#include <set>
#include <vector>

#include "core/real.h"

namespace horde {

class CollisionCounter {
 public:
  CollisionCounter() = default;         // disabled: record() must not be called
  explicit CollisionCounter(Index slots);  // tracks slots [0, slots)

  bool enabled() const noexcept { return !owner_.empty(); }  // constructed with slots > 0
  // Notes that `key` landed in `slot` (slot < slots). Allocates only on a new colliding key.
  void record(Index slot, std::uint64_t key);
  std::uint64_t collisions() const noexcept { return colliders_.size(); }  // distinct colliding keys
  std::size_t occupied() const noexcept { return occupied_count_; }        // slots owned by some key
  void reset() noexcept;  // forgets owners and colliders: counting starts afresh

 private:
  std::vector<std::uint64_t> owner_;    // per slot: the full key that first claimed it
  std::vector<std::uint8_t> occupied_;  // per slot: 1 once claimed (every key value is legal)
  std::set<std::uint64_t> colliders_;   // keys found in a slot owned by another key; ordered, deterministic
  std::size_t occupied_count_ = 0;      // number of claimed slots
};

}  // namespace horde
