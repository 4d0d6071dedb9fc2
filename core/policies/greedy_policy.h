// Greedy: π(a|s) = 1 for a = argmax of the values, ties to the lowest index (argmax.h), else 0.
#pragma once

#include "core/policies/policy.h"

namespace horde {

class GreedyPolicy final : public Policy {
 public:
  explicit GreedyPolicy(Index actions);  // InvalidParameter unless actions >= 1

 protected:
  void compute(const Real* values, Real* probs) const noexcept override;
};

}  // namespace horde
