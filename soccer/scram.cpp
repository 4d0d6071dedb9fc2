#include "soccer/scram.h"

#include <algorithm>
#include <bit>
#include <limits>
#include <stdexcept>

namespace horde::soccer {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void require_sizes(int m, int k) {
  if (m < 0 || k > kMaxScramPositions || m > k) throw std::invalid_argument("SCRAM: need 0 <= agents <= positions <= 12");
}

}  // namespace

ScramSolver::ScramSolver() { best_.fill(0); choice_.fill(-1); }

ScramCost ScramSolver::solve(const Vec2* agents, int m, const Vec2* positions, int k, int* position_of) {
  require_sizes(m, k);
  const int masks = 1 << k;
  double d2[kMaxScramPositions][kMaxScramPositions];
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < k; ++j) d2[i][j] = norm2(agents[i] - positions[j]);

  // Pass 1: the bottleneck. Agent i = popcount(mask) - 1 takes the position added last.
  best_[0] = 0;
  for (int mask = 1; mask < masks; ++mask) {
    const int i = std::popcount(static_cast<unsigned>(mask)) - 1;
    if (i >= m) continue;
    double b = kInf;
    for (int j = 0; j < k; ++j)
      if (mask & (1 << j)) b = std::min(b, std::max(best_[mask ^ (1 << j)], d2[i][j]));
    best_[mask] = b;
  }
  double bottleneck = kInf;
  for (int mask = 0; mask < masks; ++mask)
    if (std::popcount(static_cast<unsigned>(mask)) == m) bottleneck = std::min(bottleneck, best_[mask]);
  if (m == 0) bottleneck = 0;

  // Pass 2: least sum of squares using only walks no longer than the bottleneck.
  best_[0] = 0;
  for (int mask = 1; mask < masks; ++mask) {
    const int i = std::popcount(static_cast<unsigned>(mask)) - 1;
    if (i >= m) continue;
    double s = kInf;
    int pick = -1;
    for (int j = 0; j < k; ++j) {
      if (!(mask & (1 << j)) || d2[i][j] > bottleneck) continue;
      const double candidate = best_[mask ^ (1 << j)] + d2[i][j];
      if (candidate < s) {
        s = candidate;
        pick = j;
      }
    }
    best_[mask] = s;
    choice_[mask] = static_cast<std::int8_t>(pick);
  }
  int final_mask = 0;
  double sum = kInf;
  for (int mask = 0; mask < masks; ++mask) {
    if (std::popcount(static_cast<unsigned>(mask)) == m && best_[mask] < sum) {
      sum = best_[mask];
      final_mask = mask;
    }
  }
  if (m == 0) sum = 0;
  for (int i = m - 1, mask = final_mask; i >= 0; --i) {
    const int j = choice_[mask];
    position_of[i] = j;
    mask ^= 1 << j;
  }
  return {bottleneck, sum};
}

ScramCost scram_brute_force(const Vec2* agents, int m, const Vec2* positions, int k, int* position_of) {
  require_sizes(m, k);
  // Every permutation of the k positions; the first m entries are the agents' positions.
  std::array<int, kMaxScramPositions> perm{};
  for (int j = 0; j < k; ++j) perm[j] = j;
  ScramCost best{kInf, kInf};
  do {
    ScramCost c;
    for (int i = 0; i < m; ++i) {
      const double d = norm2(agents[i] - positions[perm[i]]);
      c.max_squared = std::max(c.max_squared, d);
      c.sum_squared += d;
    }
    if (c.max_squared < best.max_squared || (c.max_squared == best.max_squared && c.sum_squared < best.sum_squared)) {
      best = c;
      for (int i = 0; i < m; ++i) position_of[i] = perm[i];
    }
  } while (std::next_permutation(perm.begin(), perm.begin() + k));
  if (m == 0) best = {0, 0};
  return best;
}

}  // namespace horde::soccer
