#include "core/features/tile_hash.h"

#include <gtest/gtest.h>

#include "core/rng.h"

namespace horde {
namespace {

TEST(TileHash, MixIsSplitmix64) {
  // The first splitmix64 output for seed 0 is the published 0xe220a8397b1dcdaf.
  EXPECT_EQ(tile_mix(0), 0xe220a8397b1dcdafull);
  for (std::uint64_t x : {1ull, 42ull, 0xdeadbeefull, ~0ull}) EXPECT_EQ(tile_mix(x), mix64(x));
}

TEST(TileHash, KeyPacksGroupTilingAndCoordinateWithoutLoss) {
  EXPECT_EQ(tile_key(0, 0, 0), 0u);
  EXPECT_EQ(tile_key(3, 15, 7), (3ull << 48) | (15ull << 32) | 7ull);
  EXPECT_NE(tile_key(0, 1, 0), tile_key(1, 0, 0));
  EXPECT_EQ(tile_key_extend(5, 9), tile_mix(5) ^ 9u);
}

TEST(TileHash, SlotIsMultiplyShiftOfTheTop32Bits) {
  EXPECT_EQ(tile_slot(0, 10), 0u);
  EXPECT_EQ(tile_slot(1ull << 63, 10), 5u);              // 2^31 * 10 / 2^32
  EXPECT_EQ(tile_slot(0xffffffff00000000ull, 10), 9u);   // just below 10
  EXPECT_EQ(tile_slot(0x00000000ffffffffull, 10), 0u);   // low bits are ignored
  EXPECT_EQ(tile_slot(0x4000000000000000ull, 1000000), 250000u);
}

}  // namespace
}  // namespace horde
