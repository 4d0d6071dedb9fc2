// magnitude_positions, the scan behind a capped trace's evictions: every version (portable
// SSE2/scalar, AVX-512 where this CPU has it) gives exactly the positions a plain loop gives,
// in order, with outputs of exactly n + 16 positions (ASan checks the vector stores' bounds).
#include "core/learners/magnitude_scan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "core/rng.h"

namespace horde {
namespace {

using Scan = MagnitudeScan (*)(const Real*, std::size_t, Real, Real, std::uint32_t*, std::uint32_t*) noexcept;

struct Found {
  std::vector<std::uint32_t> below, between;
};

Found run(Scan scan, const std::vector<Real>& s, Real low, Real high) {
  const std::size_t room = s.size() + 16;  // exactly what the contract asks for
  const std::unique_ptr<std::uint32_t[]> below(new std::uint32_t[room]), between(new std::uint32_t[room]);
  const MagnitudeScan counts = scan(s.data(), s.size(), low, high, below.get(), between.get());
  return {{below.get(), below.get() + counts.below}, {between.get(), between.get() + counts.between}};
}

Found plain_loop(const std::vector<Real>& s, Real low, Real high) {
  Found f;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const Real m = std::abs(s[k]);
    if (m < low) f.below.push_back(static_cast<std::uint32_t>(k));
    if (m >= low && m < high) f.between.push_back(static_cast<std::uint32_t>(k));
  }
  return f;
}

// 37 entries: two chunks of 16 and a tail of 5, with NaN, ±∞, ±0, a subnormal and both edges.
std::vector<Real> hand_case() {
  const Real nan = std::numeric_limits<Real>::quiet_NaN(), inf = std::numeric_limits<Real>::infinity();
  std::vector<Real> s(37, Real(5));
  s[0] = 0.5f;      // below
  s[1] = -0.25f;    // below
  s[3] = nan;       // neither
  s[4] = 0;         // below
  s[5] = 1e-40f;    // below (subnormal)
  s[6] = -0.0f;     // below
  s[9] = 0.6f;      // between (= low)
  s[15] = -1.5f;    // between
  s[16] = 2;        // neither (= high)
  s[17] = -inf;     // neither
  s[20] = 0.59f;    // below
  s[31] = 1.99f;    // between
  s[33] = -0.1f;    // below (tail)
  s[36] = 0.7f;     // between (tail)
  return s;
}

void expect_hand_case(Scan scan) {
  const Found f = run(scan, hand_case(), 0.6f, 2);
  EXPECT_EQ(f.below, (std::vector<std::uint32_t>{0, 1, 4, 5, 6, 20, 33}));
  EXPECT_EQ(f.between, (std::vector<std::uint32_t>{9, 15, 31, 36}));
}

// Random traces of every length up to 100 (all tails), values spread over many octaves with
// a few specials, edges anywhere (low = 0 and low = high included).
void expect_plain_loop_on_random_traces(Scan scan) {
  Rng rng(2026);
  const Real specials[] = {0, -0.0f, std::numeric_limits<Real>::quiet_NaN(), std::numeric_limits<Real>::infinity(),
                           std::numeric_limits<Real>::denorm_min(), std::numeric_limits<Real>::max()};
  std::size_t compared = 0;
  for (int trial = 0; trial < 600; ++trial) {
    std::vector<Real> s(static_cast<std::size_t>(trial % 101));
    for (Real& x : s) {
      const double u = rng.uniform();
      x = u < 0.05 ? specials[rng.below(6)] : static_cast<Real>(std::ldexp(u, static_cast<int>(rng.below(40)) - 20));
      if (rng.bernoulli(0.5)) x = -x;
    }
    Real low = static_cast<Real>(std::ldexp(rng.uniform(), static_cast<int>(rng.below(40)) - 20));
    Real high = static_cast<Real>(std::ldexp(rng.uniform(), static_cast<int>(rng.below(40)) - 20));
    if (low > high) std::swap(low, high);
    if (trial % 7 == 0) low = 0;
    if (trial % 11 == 0) high = low;
    const Found expected = plain_loop(s, low, high), got = run(scan, s, low, high);
    ASSERT_EQ(got.below, expected.below) << "trial " << trial;
    ASSERT_EQ(got.between, expected.between) << "trial " << trial;
    compared += expected.below.size() + expected.between.size();
  }
  EXPECT_GT(compared, 5000u);  // the edges fell inside the values, not beside them
}

TEST(MagnitudeScan, PortableVersionFindsTheHandCheckedPositions) { expect_hand_case(magnitude_positions_portable); }

TEST(MagnitudeScan, PortableVersionAgreesWithAPlainLoop) {
  expect_plain_loop_on_random_traces(magnitude_positions_portable);
}

TEST(MagnitudeScan, DispatchedVersionAgreesWithAPlainLoop) {
  expect_hand_case(magnitude_positions);
  expect_plain_loop_on_random_traces(magnitude_positions);
}

#if defined(__x86_64__) && !defined(HORDE_REAL_DOUBLE)
TEST(MagnitudeScan, Avx512VersionAgreesWithAPlainLoop) {
  if (!cpu_has_avx512()) GTEST_SKIP() << "this CPU has no AVX-512F";
  expect_hand_case(magnitude_positions_avx512);
  expect_plain_loop_on_random_traces(magnitude_positions_avx512);
}
#endif

}  // namespace
}  // namespace horde
