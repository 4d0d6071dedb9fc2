// Gibbs (softmax) policy: π(a|s) = exp(p_a / T) / Σ_b exp(p_b / T) for preferences p and
// temperature T, computed stably (the largest preference is subtracted first).
#pragma once

#include <cstddef>

#include "core/policies/policy.h"

namespace horde {

// out[a] = softmax(preferences / temperature)[a] for n entries; temperature > 0, n >= 1.
// Stable for any finite preferences (no overflow; the largest gets exp(0) = 1). out may alias preferences.
void gibbs_probabilities(const Real* preferences, std::size_t n, Real temperature, Real* out) noexcept;

class GibbsPolicy final : public Policy {
 public:
  GibbsPolicy(Index actions, Real temperature = 1);  // InvalidParameter unless actions >= 1, T > 0 finite
  Real temperature() const noexcept { return temperature_; }  // T

 protected:
  void compute(const Real* preferences, Real* probs) const noexcept override;

 private:
  Real temperature_;
};

}  // namespace horde
