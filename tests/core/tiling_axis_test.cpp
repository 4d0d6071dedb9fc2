#include "core/features/tiling_axis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/features/non_finite_input.h"

namespace horde {
namespace {

// [0, 1], 4 tiles of width 1/4, 4 tilings: 16 sub-cells of width 1/16 (exact in binary).
TileVariable unit(bool wrap = false) { return {.input = 2, .min = 0, .max = 1, .resolution = 4, .wrap = wrap}; }

TEST(TilingAxis, CellIsTheSubCellOfWidthWOverN) {
  const TilingAxis axis(unit(), 4, 0);
  EXPECT_EQ(axis.cells(), 16u);
  EXPECT_EQ(axis.input(), 2u);
  EXPECT_EQ(axis.cell(0.0), 0u);
  EXPECT_EQ(axis.cell(0.3), 4u);         // 0.3 * 16 = 4.8
  EXPECT_EQ(axis.cell(5.0 / 16), 5u);    // a sub-cell's lower edge belongs to it
  EXPECT_EQ(axis.cell(5.0 / 16 - 1e-12), 4u);
  EXPECT_EQ(axis.cell(0.999), 15u);
}

TEST(TilingAxis, ClampsOutsideTheRangeAndMaxBelongsToTheLastSubCell) {
  const TilingAxis axis(unit(), 4, 0);
  EXPECT_EQ(axis.cell(1.0), 15u);
  EXPECT_EQ(axis.cell(7.0), 15u);
  EXPECT_EQ(axis.cell(-5.0), 0u);
  EXPECT_EQ(axis.cell(std::numeric_limits<double>::infinity()), 15u);
  EXPECT_EQ(axis.cell(-std::numeric_limits<double>::infinity()), 0u);
}

TEST(TilingAxis, CoordinateUsesOddDisplacementPerDimension) {
  const TilingAxis x(unit(), 4, 0);  // displacement 1 sub-cell per tiling
  const TilingAxis y(unit(), 4, 1);  // displacement 3 sub-cells per tiling
  // floor((cell + k * (2d + 1)) / 4)
  EXPECT_EQ(x.coordinate(4, 0), 1u);
  EXPECT_EQ(x.coordinate(4, 3), 1u);   // (4 + 3) / 4
  EXPECT_EQ(x.coordinate(5, 3), 2u);   // (5 + 3) / 4
  EXPECT_EQ(y.coordinate(4, 1), 1u);   // (4 + 3) / 4
  EXPECT_EQ(y.coordinate(4, 2), 2u);   // (4 + 6) / 4
  EXPECT_EQ(y.coordinate(4, 3), 3u);   // (4 + 9) / 4
  EXPECT_EQ(y.coordinate(15, 3), 6u);  // (15 + 9) / 4: non-wrapped coordinates run past resolution
}

TEST(TilingAxis, WrappedAxisReducesModuloThePeriod) {
  const TilingAxis axis(unit(true), 4, 0);
  EXPECT_EQ(axis.cell(1.0), 0u);   // max is min again
  EXPECT_EQ(axis.cell(1.3), 4u);   // 0.3 * 16
  EXPECT_EQ(axis.cell(-0.7), 4u);  // -0.7 + 1 = 0.3
  EXPECT_EQ(axis.cell(-3.0), 0u);
  EXPECT_EQ(axis.cell(2.0 + 15.5 / 16), 15u);
  // The tile across the seam: sub-cell 15 and sub-cell 0 share tiling 3's tile (15+3)/4 = 4 = 0 mod 4.
  EXPECT_EQ(axis.coordinate(15, 3), 0u);
  EXPECT_EQ(axis.coordinate(0, 3), 0u);
  EXPECT_EQ(axis.coordinate(15, 0), 3u);
}

TEST(TilingAxis, NaNThrowsNamingTheInput) {
  const TilingAxis axis(unit(), 4, 0);
  try {
    axis.cell(std::nan(""));
    FAIL() << "expected NonFiniteInput";
  } catch (const NonFiniteInput& e) {
    EXPECT_EQ(e.input(), 2u);
    EXPECT_TRUE(std::isnan(e.value()));
    EXPECT_STREQ(e.what(), "TileCoder: input 2 = nan: NaN cannot be tiled");
  }
}

TEST(TilingAxis, InfiniteInputOnAWrappedAxisThrows) {
  const TilingAxis axis(unit(true), 4, 0);
  try {
    axis.cell(std::numeric_limits<double>::infinity());
    FAIL() << "expected NonFiniteInput";
  } catch (const NonFiniteInput& e) {
    EXPECT_EQ(e.input(), 2u);
    EXPECT_STREQ(e.what(), "TileCoder: input 2 = inf: a wrapped (periodic) variable must be finite");
  }
  EXPECT_THROW(axis.cell(std::nan("")), NonFiniteInput);
}

}  // namespace
}  // namespace horde
