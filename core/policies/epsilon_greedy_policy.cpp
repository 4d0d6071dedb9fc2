#include "core/policies/epsilon_greedy_policy.h"

#include "core/check.h"
#include "core/policies/argmax.h"

namespace horde {

EpsilonGreedyPolicy::EpsilonGreedyPolicy(Index actions, Real epsilon) : Policy(actions), epsilon_(epsilon) {
  require_in_range("EpsilonGreedyPolicy", "epsilon", epsilon, 0, 1);
}

void EpsilonGreedyPolicy::compute(const Real* values, Real* probs) const noexcept {
  const Index n = actions();
  const Index best = argmax_lowest(values, n);
  const Real spread = epsilon_ / static_cast<Real>(n);
  for (Index a = 0; a < n; ++a) probs[a] = spread;
  probs[best] += 1 - epsilon_;
}

}  // namespace horde
