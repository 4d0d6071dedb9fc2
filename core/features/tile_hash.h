// The hash that turns a tile's coordinates into a feature index. Fixed integer arithmetic
// only (no std::hash, no pointer values, no floating point), so an index is the same on every
// run, compiler and platform; tests pin a few values so that a change is caught.
#pragma once

#include <cstdint>

#include "core/real.h"

namespace horde {

// Adds the golden-ratio increment and applies the splitmix64 finalizer: a bijection on 64 bits
// whose every output bit depends on every input bit. Same function as mix64() in core/rng.h,
// inline here because encode() calls it once per tile.
constexpr std::uint64_t tile_mix(std::uint64_t x) noexcept {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// Packs (group, tiling, first coordinate) into one 64-bit word without loss: group and tiling
// take 16 bits each (validate() bounds them), the coordinate the low 32 bits.
constexpr std::uint64_t tile_key(std::uint64_t group, std::uint64_t tiling, std::uint64_t coordinate) noexcept {
  return (group << 48) | (tiling << 32) | coordinate;
}

// Folds one more coordinate of a jointly tiled group into the key.
constexpr std::uint64_t tile_key_extend(std::uint64_t key, std::uint64_t coordinate) noexcept {
  return tile_mix(key) ^ coordinate;
}

// Maps a 64-bit hash uniformly onto [0, slots) by multiply-shift on its top 32 bits
// (floor(h_hi * slots / 2^32)): the uniformity of `h % slots` without a division per tile.
constexpr Index tile_slot(std::uint64_t hash, Index slots) noexcept {
  return static_cast<Index>(((hash >> 32) * static_cast<std::uint64_t>(slots)) >> 32);
}

}  // namespace horde
