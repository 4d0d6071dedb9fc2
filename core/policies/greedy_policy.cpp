#include "core/policies/greedy_policy.h"

#include "core/policies/argmax.h"

namespace horde {

GreedyPolicy::GreedyPolicy(Index actions) : Policy(actions) {}

void GreedyPolicy::compute(const Real* values, Real* probs) const noexcept {
  const Index n = actions();
  const Index best = argmax_lowest(values, n);
  for (Index a = 0; a < n; ++a) probs[a] = a == best ? Real(1) : Real(0);
}

}  // namespace horde
