// SCRAM role assignment (MacAlpine, Price, Stone, AAAI 2015): map m agents to m of k >= m
// positions so that the longest distance any agent walks is minimal and, among those
// mappings, the sum of squared distances is minimal. Exact dynamic programming over subsets
// of positions (k <= kMaxScramPositions), with preallocated tables.
#pragma once

#include <array>
#include <cstdint>

#include "soccer/vec2.h"

namespace horde::soccer {

// Largest number of positions (the 12 choosable roles).
inline constexpr int kMaxScramPositions = 12;

// The cost of an assignment, compared lexicographically.
struct ScramCost {
  double max_squared = 0;  // the longest walk, squared
  double sum_squared = 0;  // the sum of squared walks
};

// Solver with its tables allocated once.
class ScramSolver {
 public:
  // Allocates nothing after construction.
  ScramSolver();
  // Fills position_of[i] (0..k-1, all distinct) for agents i < m; requires m <= k <= 12.
  ScramCost solve(const Vec2* agents, int m, const Vec2* positions, int k, int* position_of);

 private:
  // Best cost and last choice per subset of positions.
  std::array<double, 1 << kMaxScramPositions> best_;
  std::array<std::int8_t, 1 << kMaxScramPositions> choice_;
};

// The same optimum by trying every injective mapping (for tests; m <= k <= 9).
ScramCost scram_brute_force(const Vec2* agents, int m, const Vec2* positions, int k, int* position_of);

}  // namespace horde::soccer
