// Uniform random: π(a|s) = 1/n whatever the preferences.
#pragma once

#include "core/policies/policy.h"

namespace horde {

class UniformPolicy final : public Policy {
 public:
  explicit UniformPolicy(Index actions);  // InvalidParameter unless actions >= 1

 protected:
  void compute(const Real* preferences, Real* probs) const noexcept override;
};

}  // namespace horde
