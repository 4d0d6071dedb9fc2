// ε-greedy: π(a|s) = ε/n for every action, plus 1 − ε for the greedy action. Ties: the greedy
// mass goes to the LOWEST maximising index (argmax.h), the same rule as GreedyPolicy and
// Greedy-GQ, so ρ = π/π_b of a greedy target stays consistent with this behaviour.
#pragma once

#include "core/policies/policy.h"

namespace horde {

class EpsilonGreedyPolicy final : public Policy {
 public:
  EpsilonGreedyPolicy(Index actions, Real epsilon);  // InvalidParameter unless actions >= 1, ε in [0, 1]
  Real epsilon() const noexcept { return epsilon_; }  // ε

 protected:
  void compute(const Real* values, Real* probs) const noexcept override;

 private:
  Real epsilon_;
};

}  // namespace horde
