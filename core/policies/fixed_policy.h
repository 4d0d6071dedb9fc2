// A fixed distribution over actions, whatever the state (e.g. the random walk's
// "left with probability 0.3"). The given weights are normalised once at construction.
#pragma once

#include <span>
#include <vector>

#include "core/policies/policy.h"

namespace horde {

class FixedPolicy final : public Policy {
 public:
  // InvalidParameter unless distribution is non-empty, every entry finite and >= 0, with a
  // positive sum (entries are divided by the sum, so {3, 7} is {0.3, 0.7}).
  explicit FixedPolicy(std::span<const Real> distribution);
  std::span<const Real> distribution() const noexcept { return distribution_; }  // π(·), normalised

 protected:
  void compute(const Real* preferences, Real* probs) const noexcept override;

 private:
  std::vector<Real> distribution_;
};

}  // namespace horde
