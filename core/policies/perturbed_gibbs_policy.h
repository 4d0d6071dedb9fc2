// The paper's behaviour for Off-PAC (§5.2): "the learned Gibbs distribution ... with
// probability 0.01 perturbed using β = 0.5", written there as e^{uφ+β}/Σ_b e^{uφ+β}, which is
// literally the plain Gibbs policy (β cancels). The meaningful reading implemented here:
// with probability p one action k, chosen uniformly, has its preference raised by β before
// the Gibbs distribution is taken. π_b is then the exact mixture
//   π_b(a|s) = (1 − p)·G(a) + p·(1/n)·Σ_k G_k(a),
// G = Gibbs(preferences / T), G_k = Gibbs with preference k raised by β (then / T),
// computed in O(n) (G_k differs from G only through its normaliser), so ρ = π/π_b is exact.
#pragma once

#include "core/policies/policy.h"

namespace horde {

class PerturbedGibbsPolicy final : public Policy {
 public:
  // InvalidParameter unless actions >= 1, p in [0, 1], β finite, temperature > 0 finite.
  PerturbedGibbsPolicy(Index actions, Real probability = Real(0.01), Real beta = Real(0.5), Real temperature = 1);
  Real probability() const noexcept { return probability_; }  // p: chance of a perturbation
  Real beta() const noexcept { return beta_; }                // β: added to one preference
  Real temperature() const noexcept { return temperature_; }  // T

 protected:
  void compute(const Real* preferences, Real* probs) const noexcept override;

 private:
  Real probability_;
  Real beta_;
  Real temperature_;
};

}  // namespace horde
