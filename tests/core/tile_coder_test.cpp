#include "core/features/tile_coder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/features/non_finite_input.h"
#include "core/features/tile_hash.h"
#include "core/rng.h"

namespace horde {
namespace {

std::vector<Index> indices(const SparseVector& v) { return {v.indices(), v.indices() + v.size()}; }

// Positions k where a and b (same size) hold different indices.
std::vector<std::size_t> changed_positions(const SparseVector& a, const SparseVector& b) {
  std::vector<std::size_t> changed;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a.index(k) != b.index(k)) changed.push_back(k);
  return changed;
}

// One variable on [0, 1], 4 tiles, 4 tilings: sub-cells of width 1/16, exact in binary.
TileCoderConfig one_variable(bool wrap = false, bool bias = false) {
  TileCoderConfig config;
  config.input_count = 1;
  config.memory = 4096;
  config.bias = bias;
  config.groups = {{.variables = {{.input = 0, .min = 0, .max = 1, .resolution = 4, .wrap = wrap}}, .tilings = 4}};
  return config;
}

// x on [0, 1] with 4 tiles and y on [0, 2] with 2 tiles, tiled jointly by 4 tilings.
TileCoderConfig two_variables_jointly() {
  TileCoderConfig config;
  config.input_count = 2;
  config.memory = 4096;
  config.bias = false;
  config.groups = {{.variables = {{.input = 0, .min = 0, .max = 1, .resolution = 4},
                                  {.input = 1, .min = 0, .max = 2, .resolution = 2}},
                    .tilings = 4}};
  return config;
}

// The paper's layout: `variables` variables, each tiled alone by 16 tilings, plus a bias, into 10^6 + 1.
TileCoderConfig paper_layout(Index variables) {
  TileCoderConfig config;
  config.input_count = variables;
  config.memory = 1000001;
  config.bias = true;
  for (Index i = 0; i < variables; ++i)
    config.groups.push_back({.variables = {{.input = i, .min = -1.0 - i, .max = 2.0 + i, .resolution = 16}}, .tilings = 16});
  return config;
}

double center_of_sub_cell(int j) { return (j + 0.5) / 16; }

TEST(TileCoder, ReportsItsSizes) {
  const TileCoder coder(paper_layout(18));
  EXPECT_EQ(coder.active_count(), 289u);
  EXPECT_EQ(coder.memory(), 1000001u);
  EXPECT_EQ(coder.tile_memory(), 1000000u);
  EXPECT_TRUE(coder.has_bias());
  EXPECT_EQ(coder.bias_index(), 1000000u);
  EXPECT_EQ(coder.make_output().capacity(), 289u);
  EXPECT_EQ(TileCoder(paper_layout(38)).active_count(), 609u);
}

TEST(TileCoder, ExactlyTilingsPlusBiasActiveForEveryInput) {
  const TileCoder coder(paper_layout(18));
  SparseVector phi = coder.make_output();
  Rng rng(7);
  std::vector<double> x(18);
  for (int trial = 0; trial < 500; ++trial) {
    for (Index i = 0; i < 18; ++i) x[i] = rng.uniform(-4.0 - 3 * i, 5.0 + 3 * i);  // over and well beyond the range
    coder.encode(x.data(), phi);
    ASSERT_EQ(phi.size(), 289u);
    for (std::size_t k = 0; k + 1 < phi.size(); ++k) {
      ASSERT_LT(phi.index(k), coder.tile_memory());
      ASSERT_EQ(phi.value(k), 1.0);
    }
    ASSERT_EQ(phi.index(288), 1000000u);  // the bias comes last
    ASSERT_EQ(phi.value(288), 1.0);
  }
}

TEST(TileCoder, WithoutBiasOnlyTilesAreActive) {
  const TileCoder coder(one_variable());
  SparseVector phi = coder.make_output();
  coder.encode(std::vector<double>{0.5}, phi);
  EXPECT_EQ(phi.size(), 4u);
  EXPECT_FALSE(coder.has_bias());
  EXPECT_EQ(coder.tile_memory(), 4096u);
}

TEST(TileCoder, IndicesFollowTheDocumentedHash) {
  const TileCoder coder(two_variables_jointly());
  SparseVector phi = coder.make_output();
  coder.encode(std::vector<double>{0.3, 1.3}, phi);  // sub-cells 4 (0.3 * 16) and 5 (1.3 * 8 / 2)
  for (std::uint32_t k = 0; k < 4; ++k) {
    const std::uint64_t cx = (4 + k * 1) / 4, cy = (5 + k * 3) / 4;
    EXPECT_EQ(phi.index(k), tile_slot(tile_mix(tile_key_extend(tile_key(0, k, cx), cy)), 4096)) << "tiling " << k;
  }
}

TEST(TileCoder, PinnedIndicesCatchAChangeOfHashOrLayout) {
  const TileCoder coder(paper_layout(2));
  SparseVector phi = coder.make_output();
  coder.encode(std::vector<double>{0.25, 1.5}, phi);
  // Variable 0: [-1, 2] with 16 tiles and 16 tilings; variable 1: [-2, 3]. Then the bias.
  const std::vector<Index> expected = {739817, 84738,  471718, 499083, 127082, 763729, 12175,  805094,
                                       968775, 620755, 785414, 664213, 167800, 645935, 529810, 339404,
                                       842205, 312551, 705715, 967939, 244227, 872737, 136513, 96674,
                                       761566, 681539, 93150,  253229, 974566, 605499, 175473, 730684,
                                       1000000};
  EXPECT_EQ(indices(phi), expected);
  const TileCoder joint(two_variables_jointly());
  SparseVector psi = joint.make_output();
  joint.encode(std::vector<double>{0.3, 1.3}, psi);
  const std::vector<Index> expected_joint = {3743, 554, 3912, 2674};
  EXPECT_EQ(indices(psi), expected_joint);
}

TEST(TileCoder, ConstantInsideASubCell) {
  const TileCoder coder(one_variable());
  SparseVector a = coder.make_output(), b = coder.make_output();
  for (int j = 0; j < 16; ++j) {
    coder.encode(std::vector<double>{(j + 0.01) / 16}, a);
    for (double f : {0.2, 0.5, 0.8, 0.99}) {
      coder.encode(std::vector<double>{(j + f) / 16}, b);
      EXPECT_EQ(indices(a), indices(b)) << "sub-cell " << j << " offset " << f;
    }
  }
}

TEST(TileCoder, OneSubCellStepChangesExactlyTheTilingWhoseBoundaryIsCrossed) {
  const TileCoder coder(one_variable());
  SparseVector a = coder.make_output(), b = coder.make_output();
  for (int j = 0; j + 1 < 16; ++j) {
    coder.encode(std::vector<double>{center_of_sub_cell(j)}, a);
    coder.encode(std::vector<double>{center_of_sub_cell(j + 1)}, b);
    // Tiling k has a boundary before sub-cell j + 1 when (j + 1 + k) is a multiple of 4.
    const std::size_t crossing = static_cast<std::size_t>((4 - (j + 1) % 4) % 4);
    EXPECT_EQ(changed_positions(a, b), std::vector<std::size_t>{crossing}) << "step " << j << " -> " << j + 1;
  }
}

TEST(TileCoder, StepOfMSubCellsChangesMTilingsAndAWholeTileChangesAll) {
  const TileCoder coder(one_variable());
  SparseVector a = coder.make_output(), b = coder.make_output();
  coder.encode(std::vector<double>{center_of_sub_cell(1)}, a);
  for (int m = 1; m <= 4; ++m) {
    coder.encode(std::vector<double>{center_of_sub_cell(1 + m)}, b);
    EXPECT_EQ(changed_positions(a, b).size(), static_cast<std::size_t>(m)) << "step of " << m << " sub-cells";
  }
}

TEST(TileCoder, JointTilingUsesDisplacementOneAlongXAndThreeAlongY) {
  const TileCoder coder(two_variables_jointly());
  SparseVector a = coder.make_output(), b = coder.make_output();
  // Sub-cells are 1/16 wide along x and 2/8 = 1/4 wide along y.
  coder.encode(std::vector<double>{0.5 / 16, 0.5 / 4}, a);  // sub-cells (0, 0)
  coder.encode(std::vector<double>{1.5 / 16, 0.5 / 4}, b);  // (1, 0): (1 + k) % 4 == 0 for k = 3
  EXPECT_EQ(changed_positions(a, b), std::vector<std::size_t>{3});
  coder.encode(std::vector<double>{0.5 / 16, 1.5 / 4}, b);  // (0, 1): (1 + 3k) % 4 == 0 for k = 1
  EXPECT_EQ(changed_positions(a, b), std::vector<std::size_t>{1});
  coder.encode(std::vector<double>{0.5 / 16, 2.5 / 4}, a);  // (0, 2): (2 + 3k) % 4 == 0 for k = 2
  EXPECT_EQ(changed_positions(b, a), std::vector<std::size_t>{2});
  coder.encode(std::vector<double>{0.9 / 16, 2.9 / 4}, b);  // same sub-cells (0, 2)
  EXPECT_EQ(indices(a), indices(b));
}

TEST(TileCoder, GroupsOfTheSameVariablesHaveDifferentTiles) {
  TileCoderConfig config = one_variable();
  config.groups.push_back(config.groups[0]);  // the same tiling again, as group 1
  const TileCoder coder(config);
  SparseVector phi = coder.make_output();
  coder.encode(std::vector<double>{0.3}, phi);
  ASSERT_EQ(phi.size(), 8u);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_NE(phi.index(k), phi.index(4 + k)) << "tiling " << k;
}

TEST(TileCoder, EachGroupReadsOnlyItsOwnInput) {
  TileCoderConfig config = paper_layout(3);
  std::swap(config.groups[0].variables[0].input, config.groups[2].variables[0].input);  // group 0 reads input 2
  const TileCoder coder(config);
  SparseVector a = coder.make_output(), b = coder.make_output();
  coder.encode(std::vector<double>{0.1, 0.2, 0.3}, a);
  coder.encode(std::vector<double>{0.1, 0.2, 1.9}, b);  // input 2 moves by many tiles
  std::vector<std::size_t> expected;
  for (std::size_t k = 0; k < 16; ++k) expected.push_back(k);  // group 0's tiles, all of them
  EXPECT_EQ(changed_positions(a, b), expected);
}

TEST(TileCoder, ClampsInputsOutsideTheRange) {
  const TileCoder coder(one_variable());
  SparseVector a = coder.make_output(), b = coder.make_output();
  coder.encode(std::vector<double>{1.0}, a);
  coder.encode(std::vector<double>{15.5 / 16}, b);  // max belongs to the last sub-cell
  EXPECT_EQ(indices(a), indices(b));
  coder.encode(std::vector<double>{1e9}, b);
  EXPECT_EQ(indices(a), indices(b));
  coder.encode(std::vector<double>{0.0}, a);
  coder.encode(std::vector<double>{-3.0}, b);
  EXPECT_EQ(indices(a), indices(b));
}

TEST(TileCoder, WrappedVariableJoinsMaxToMin) {
  const TileCoder wrapped(one_variable(/*wrap=*/true));
  SparseVector a = wrapped.make_output(), b = wrapped.make_output();
  wrapped.encode(std::vector<double>{0.0}, a);
  wrapped.encode(std::vector<double>{1.0}, b);
  EXPECT_EQ(indices(a), indices(b));
  wrapped.encode(std::vector<double>{-2.0}, b);
  EXPECT_EQ(indices(a), indices(b));
  wrapped.encode(std::vector<double>{0.3}, a);
  wrapped.encode(std::vector<double>{1.3}, b);
  EXPECT_EQ(indices(a), indices(b));
  wrapped.encode(std::vector<double>{-0.7}, b);
  EXPECT_EQ(indices(a), indices(b));
  // Crossing the seam from the last sub-cell to the first is one sub-cell step: only tiling 0,
  // whose boundary lies on the seam, changes.
  wrapped.encode(std::vector<double>{center_of_sub_cell(15)}, a);
  wrapped.encode(std::vector<double>{center_of_sub_cell(0)}, b);
  EXPECT_EQ(changed_positions(a, b), std::vector<std::size_t>{0});
  // Without wrap the two ends of the range share no tile.
  const TileCoder clamped(one_variable(/*wrap=*/false));
  clamped.encode(std::vector<double>{center_of_sub_cell(15)}, a);
  clamped.encode(std::vector<double>{center_of_sub_cell(0)}, b);
  EXPECT_EQ(changed_positions(a, b).size(), 4u);
}

TEST(TileCoder, NaNInputThrowsNamingTheInput) {
  const TileCoder coder(paper_layout(4));
  SparseVector phi = coder.make_output();
  std::vector<double> x = {0, 1, std::nan(""), 3};
  try {
    coder.encode(x, phi);
    FAIL() << "expected NonFiniteInput";
  } catch (const NonFiniteInput& e) {
    EXPECT_EQ(e.input(), 2u);
    EXPECT_STREQ(e.what(), "TileCoder: input 2 = nan: NaN cannot be tiled");
  }
  EXPECT_THROW(coder.encode(x, phi), std::domain_error);  // NonFiniteInput is a std::domain_error
}

TEST(TileCoder, RejectsATooSmallOutputOrInput) {
  const TileCoder coder(one_variable(false, /*bias=*/true));
  SparseVector small(4);
  try {
    coder.encode(std::vector<double>{0.5}, small);
    FAIL() << "expected std::length_error";
  } catch (const std::length_error& e) {
    EXPECT_STREQ(e.what(), "TileCoder::encode: output capacity 4 is below the 5 active features");
  }
  SparseVector phi = coder.make_output();
  try {
    coder.encode(std::span<const double>{}, phi);
    FAIL() << "expected std::length_error";
  } catch (const std::length_error& e) {
    EXPECT_STREQ(e.what(), "TileCoder::encode: 0 inputs given, expected 1");
  }
}

TEST(TileCoder, CountsEveryDistinctKeyThatLandsInAnOwnedSlot) {
  TileCoderConfig config = one_variable();
  config.groups[0].tilings = 1;  // one tiling: sub-cells are tiles, 4 keys in all
  config.memory = 1;             // every key lands in slot 0
  config.count_collisions = true;
  TileCoder coder(config);
  SparseVector phi = coder.make_output();
  EXPECT_TRUE(coder.counts_collisions());
  coder.encode(std::vector<double>{0.1}, phi);
  EXPECT_EQ(coder.collisions(), 0u);  // the first key owns slot 0
  coder.encode(std::vector<double>{0.1}, phi);
  EXPECT_EQ(coder.collisions(), 0u);  // the owner again is no collision
  for (double x : {0.3, 0.6, 0.9}) coder.encode(std::vector<double>{x}, phi);
  EXPECT_EQ(coder.collisions(), 3u);
  for (double x : {0.3, 0.6, 0.9, 0.1}) coder.encode(std::vector<double>{x}, phi);
  EXPECT_EQ(coder.collisions(), 3u);  // each colliding key counts once
  EXPECT_EQ(coder.occupied_slots(), 1u);
  coder.reset_collisions();
  EXPECT_EQ(coder.collisions(), 0u);
  EXPECT_EQ(coder.occupied_slots(), 0u);
  coder.encode(std::vector<double>{0.9}, phi);  // 0.9 now owns the slot
  coder.encode(std::vector<double>{0.1}, phi);
  EXPECT_EQ(coder.collisions(), 1u);
}

TEST(TileCoder, CollisionCountMatchesAnIndependentCount) {
  // 2 variables x 4 tilings x 16 tiles into 8 slots: collisions are many and hash-dependent;
  // count them here from the documented hash and compare.
  TileCoderConfig config;
  config.input_count = 2;
  config.memory = 9;  // 8 slots for tiles + the bias (which never counts)
  config.count_collisions = true;
  for (Index i = 0; i < 2; ++i)
    config.groups.push_back({.variables = {{.input = i, .min = 0, .max = 1, .resolution = 16}}, .tilings = 4});
  TileCoder coder(config);
  SparseVector phi = coder.make_output();
  std::map<Index, std::set<std::uint64_t>> keys_per_slot;
  std::map<Index, std::uint64_t> owner;
  std::set<std::uint64_t> colliders;
  for (int j = 0; j < 64; ++j) {
    const double x0 = (j + 0.5) / 64, x1 = 1 - (j + 0.5) / 64;
    coder.encode(std::vector<double>{x0, x1}, phi);
    const std::uint64_t cells[2] = {static_cast<std::uint64_t>(j), static_cast<std::uint64_t>(63 - j)};
    for (std::uint64_t g = 0; g < 2; ++g)
      for (std::uint64_t k = 0; k < 4; ++k) {
        const std::uint64_t hash = tile_mix(tile_key(g, k, (cells[g] + k) / 4));
        const Index slot = tile_slot(hash, 8);
        ASSERT_EQ(phi.index(g * 4 + k), slot);
        if (!owner.count(slot)) owner[slot] = hash;
        else if (owner[slot] != hash) colliders.insert(hash);
      }
  }
  // Per group, tiling 0 sees 16 tiles and tilings 1..3 see 17 each: 2 x 67 = 134 distinct keys in 8 slots.
  EXPECT_EQ(owner.size(), 8u);
  EXPECT_EQ(colliders.size(), 134u - 8u);
  EXPECT_EQ(coder.collisions(), colliders.size());
  EXPECT_EQ(coder.occupied_slots(), 8u);
}

TEST(TileCoder, DoesNotCountCollisionsUnlessAsked) {
  TileCoderConfig config = one_variable();
  config.memory = 4;
  TileCoder coder(config);
  SparseVector phi = coder.make_output();
  for (double x : {0.1, 0.3, 0.6, 0.9}) coder.encode(std::vector<double>{x}, phi);
  EXPECT_FALSE(coder.counts_collisions());
  EXPECT_EQ(coder.collisions(), 0u);
  EXPECT_EQ(coder.occupied_slots(), 0u);
}

TEST(TileCoder, KeepsTheConfigAsGiven) {
  const TileCoder coder(two_variables_jointly());
  ASSERT_EQ(coder.config().groups.size(), 1u);
  EXPECT_EQ(coder.config().groups[0].variables[1].max, 2.0);
  EXPECT_EQ(coder.config().groups[0].variables[1].resolution, 2u);
}

}  // namespace
}  // namespace horde
