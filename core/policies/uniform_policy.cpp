#include "core/policies/uniform_policy.h"

namespace horde {

UniformPolicy::UniformPolicy(Index actions) : Policy(actions) {}

void UniformPolicy::compute(const Real*, Real* probs) const noexcept {
  const Index n = actions();
  const Real p = 1 / static_cast<Real>(n);
  for (Index a = 0; a < n; ++a) probs[a] = p;
}

}  // namespace horde
