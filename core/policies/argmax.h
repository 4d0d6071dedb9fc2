// The project's one tie rule for greedy choices: the LOWEST index among the maximisers.
// Deterministic and RNG-free, shared by GreedyPolicy, EpsilonGreedyPolicy and Greedy-GQ's A*,
// so that a greedy target and its learner agree on every tie.
#pragma once

#include <cstddef>

#include "core/real.h"

namespace horde {

// Index of the largest of values[0..n), the lowest such index on ties; n >= 1. NaN entries
// never win (a comparison with NaN is false) unless values[0] is NaN.
inline Index argmax_lowest(const Real* values, std::size_t n) noexcept {
  Index best = 0;
  for (std::size_t a = 1; a < n; ++a)
    if (values[a] > values[best]) best = static_cast<Index>(a);
  return best;
}

}  // namespace horde
