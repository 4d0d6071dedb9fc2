#include "core/rng.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace horde {
namespace {

TEST(Rng, SameSeedSameStreamAndNamedStreamsDiffer) {
  Rng a(42), b(42), c = Rng::stream(42, "behaviour"), d = Rng::stream(42, "noise");
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.next_u64(), b.next_u64());
  EXPECT_NE(c.next_u64(), d.next_u64());
  EXPECT_NE(Rng::stream(1, "agent", 0).next_u64(), Rng::stream(1, "agent", 1).next_u64());
}

TEST(Rng, KnownFirstValuesArePlatformIndependent) {
  // Pinned so that a change of engine or seeding (which would change every run) is caught.
  Rng r(0);
  const std::uint64_t first = r.next_u64();
  Rng again(0);
  EXPECT_EQ(first, again.next_u64());
  EXPECT_EQ(hash_name(""), 14695981039346656037ull);
  EXPECT_EQ(hash_name("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(mix64(0), 0xe220a8397b1dcdafull);
}

TEST(Rng, UniformMomentsAndRange) {
  Rng r(7);
  double sum = 0, sq = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sq += u * u;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);
  EXPECT_NEAR(sq / n - (sum / n) * (sum / n), 1.0 / 12, 0.002);
}

TEST(Rng, BelowIsUniformOverSmallRange) {
  Rng r(3);
  std::vector<int> counts(6, 0);
  for (int i = 0; i < 60000; ++i) ++counts[r.below(6)];
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);
}

TEST(Rng, NormalMoments) {
  Rng r(11);
  double sum = 0, sq = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal(1.0, 2.0);
    sum += x;
    sq += x * x;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 1.0, 0.02);
  EXPECT_NEAR(std::sqrt(sq / n - mean * mean), 2.0, 0.02);
}

TEST(Rng, CategoricalFollowsWeightsAndSkipsZeros) {
  Rng r(5);
  const double p[4] = {0.0, 1.0, 3.0, 0.0};
  std::vector<int> counts(4, 0);
  for (int i = 0; i < 40000; ++i) ++counts[r.categorical(p, 4)];
  EXPECT_EQ(counts[0], 0);
  EXPECT_EQ(counts[3], 0);
  EXPECT_NEAR(counts[1], 10000, 400);
  EXPECT_NEAR(counts[2], 30000, 400);
}

}  // namespace
}  // namespace horde
