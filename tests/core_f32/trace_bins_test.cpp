// TraceHistogram (core/learners/trace_bins.h), the bins behind a LazyTrace's cut, in the float
// build whose bins come from float bits: bin_of is monotone and lower_edge is each bin's edge;
// the counts answer rank queries across groups; a shift by whole octaves moves every count.
#include "core/learners/trace_bins.h"

#include <gtest/gtest.h>

#include <cmath>

namespace horde {
namespace {

using H = TraceHistogram;

TEST(TraceHistogram, BinsAreMonotoneInMagnitudeAndLowerEdgesBoundThem) {
  static_assert(sizeof(Real) == 4, "this test checks the float build");
  EXPECT_EQ(H::bin_of(1.0f), H::bin_of(-1.0f));  // the sign does not count
  Real previous = 0x1p-40f;
  for (Real x = previous * 1.03125f; x < 0x1p40f; x *= 1.03125f) {
    EXPECT_LE(H::bin_of(previous), H::bin_of(x)) << x;
    const int b = H::bin_of(x);
    EXPECT_LE(H::lower_edge(b), x) << x;      // x is at or above its bin's edge
    EXPECT_GT(H::lower_edge(b + 1), x) << x;  // and below the next one's
    previous = x;
  }
  EXPECT_EQ(H::bin_of(2.0f) - H::bin_of(1.0f), H::kBinsPerOctave);
}

TEST(TraceHistogram, CountsAnswerRanksAcrossGroups) {
  H h;
  h.count(3, 2);     // group 0
  h.count(100, 1);   // group 1
  h.count(4000, 4);  // the last group
  EXPECT_EQ(h.count_up_to(2), 0u);
  EXPECT_EQ(h.count_up_to(3), 2u);
  EXPECT_EQ(h.count_up_to(100), 3u);
  EXPECT_EQ(h.count_up_to(H::kBins - 1), 7u);
  EXPECT_EQ(h.lowest_bin_reaching(1), 3);
  EXPECT_EQ(h.lowest_bin_reaching(3), 100);
  EXPECT_EQ(h.lowest_bin_reaching(4), 4000);
  h.count(3, -2);
  EXPECT_EQ(h.lowest_bin_reaching(1), 100);
  h.clear();
  EXPECT_EQ(h.count_up_to(H::kBins - 1), 0u);
}

TEST(TraceHistogram, ShiftMovesEveryCountByWholeOctaves) {
  H h;
  const int one = H::bin_of(1.0f), eight = H::bin_of(8.0f);
  h.count(one, 2);
  h.count(eight, 1);
  const int by = -3 * H::kBinsPerOctave;  // stored values times 2^-3
  h.shift(one, eight, by);
  EXPECT_EQ(h.count_up_to(H::bin_of(0.125f)), 2u);
  EXPECT_EQ(h.lowest_bin_reaching(2), H::bin_of(0.125f));
  EXPECT_EQ(h.lowest_bin_reaching(3), H::bin_of(1.0f));
  EXPECT_EQ(h.count_up_to(H::kBins - 1), 3u);  // the groups were recounted
}

}  // namespace
}  // namespace horde
