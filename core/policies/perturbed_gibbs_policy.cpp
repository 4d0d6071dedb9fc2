#include "core/policies/perturbed_gibbs_policy.h"

#include <cmath>
#include <sstream>

#include "core/check.h"

namespace horde {

PerturbedGibbsPolicy::PerturbedGibbsPolicy(Index actions, Real probability, Real beta, Real temperature)
    : Policy(actions), probability_(probability), beta_(beta), temperature_(temperature) {
  require_in_range("PerturbedGibbsPolicy", "probability", probability, 0, 1);
  if (!std::isfinite(beta)) {
    std::ostringstream msg;
    msg << "PerturbedGibbsPolicy: beta = " << beta << ": expected a finite value";
    throw InvalidParameter(msg.str());
  }
  require_positive("PerturbedGibbsPolicy", "temperature", temperature);
}

void PerturbedGibbsPolicy::compute(const Real* preferences, Real* probs) const noexcept {
  // With x_a = exp((p_a − max)/T), Z = Σ x_a and c = exp(β/T) − 1, raising preference k gives
  // G_k(a) = x_a(1 + c[a = k]) / Z_k with Z_k = Z + c·x_k, so
  // (1/n) Σ_k G_k(a) = (x_a / n)(S + c / Z_a) with S = Σ_k 1/Z_k: O(n) in all.
  const Index n = actions();
  Real largest = preferences[0];
  for (Index a = 1; a < n; ++a) largest = preferences[a] > largest ? preferences[a] : largest;
  const Real inverse_t = 1 / temperature_;
  Real z = 0;
  for (Index a = 0; a < n; ++a) {
    probs[a] = std::exp((preferences[a] - largest) * inverse_t);  // x_a for now
    z += probs[a];
  }
  const Real c = std::expm1(beta_ * inverse_t);
  Real s = 0;
  for (Index k = 0; k < n; ++k) s += 1 / (z + c * probs[k]);
  const Real plain = (1 - probability_) / z;
  const Real mixed = probability_ / static_cast<Real>(n);
  for (Index a = 0; a < n; ++a) {
    const Real x = probs[a];
    probs[a] = x * (plain + mixed * (s + c / (z + c * x)));
  }
}

}  // namespace horde
