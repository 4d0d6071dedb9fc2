// changed_positions, where GTD(λ)'s held path finds the positions that moved: every version
// (branch-free scalar, AVX-512 where this CPU has it) gives exactly the positions a plain loop
// gives, in order, with an output of exactly n + 16 positions (ASan checks the vector stores).
#include "core/learners/changed_positions.h"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <memory>
#include <vector>

#include "core/rng.h"

namespace horde {
namespace {

using Diff = std::size_t (*)(const Index*, const Real*, const Index*, const Real*, std::size_t, std::uint32_t*) noexcept;

struct Pair {  // two feature vectors of the same length
  std::vector<Index> a, b;
  std::vector<Real> x, y;
};

std::vector<std::uint32_t> run(Diff diff, const Pair& p) {
  const std::size_t n = p.a.size();
  const std::unique_ptr<std::uint32_t[]> out(new std::uint32_t[n + 16]);  // exactly the contract's room
  const std::size_t count = diff(p.a.data(), p.x.data(), p.b.data(), p.y.data(), n, out.get());
  return {out.get(), out.get() + count};
}

std::vector<std::uint32_t> plain_loop(const Pair& p) {
  std::vector<std::uint32_t> out;
  for (std::size_t k = 0; k < p.a.size(); ++k)
    if (p.a[k] != p.b[k] || std::memcmp(&p.x[k], &p.y[k], sizeof(Real)) != 0) out.push_back(static_cast<std::uint32_t>(k));
  return out;
}

// n positions, each changed with probability 1/5 in its index, its value or both; values of 1,
// graded values, ±0 and NaN.
Pair random_pair(std::size_t n, Rng& rng) {
  Pair p;
  const Real nan = std::numeric_limits<Real>::quiet_NaN();
  for (std::size_t k = 0; k < n; ++k) {
    const auto i = static_cast<Index>(rng.below(1000));
    const Real choices[] = {1, 0.5f, 0, nan};
    const Real v = choices[rng.below(4)];
    p.a.push_back(i);
    p.x.push_back(v);
    const bool new_index = rng.bernoulli(0.1), new_value = rng.bernoulli(0.1);
    p.b.push_back(new_index ? i + 1 : i);
    p.y.push_back(new_value ? (v == 0 ? -v : v + 1) : v);  // 0 becomes −0: bits differ, values compare equal
  }
  return p;
}

std::vector<Diff> versions() {
  std::vector<Diff> v{changed_positions_portable, changed_positions};
#if defined(__x86_64__) && !defined(HORDE_REAL_DOUBLE)
  if (cpu_has_avx512()) v.push_back(changed_positions_avx512);
#endif
  return v;
}

TEST(ChangedPositions, EveryVersionMatchesAPlainLoopOnEveryLengthUpTo100) {
  Rng rng(3);
  for (std::size_t n = 0; n <= 100; ++n) {
    for (int trial = 0; trial < 5; ++trial) {
      const Pair p = random_pair(n, rng);
      const std::vector<std::uint32_t> expected = plain_loop(p);
      for (Diff diff : versions()) ASSERT_EQ(run(diff, p), expected) << "n = " << n;
    }
  }
}

TEST(ChangedPositions, NegativeZeroAndOneIndexApartAreChanges) {
  Pair p{{7, 8, 9}, {7, 8, 10}, {0, 1, 1}, {-0.0f, 1, 1}};
  for (Diff diff : versions()) EXPECT_EQ(run(diff, p), (std::vector<std::uint32_t>{0, 2}));
  Pair same{{1, 2}, {1, 2}, {1, 1}, {1, 1}};
  for (Diff diff : versions()) EXPECT_TRUE(run(diff, same).empty());
}

}  // namespace
}  // namespace horde
