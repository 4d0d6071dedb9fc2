#include "core/policies/gibbs_policy.h"

#include <cmath>

#include "core/check.h"

namespace horde {

void gibbs_probabilities(const Real* preferences, std::size_t n, Real temperature, Real* out) noexcept {
  Real largest = preferences[0];
  for (std::size_t a = 1; a < n; ++a) largest = preferences[a] > largest ? preferences[a] : largest;
  const Real inverse_t = 1 / temperature;
  Real sum = 0;
  for (std::size_t a = 0; a < n; ++a) {
    out[a] = std::exp((preferences[a] - largest) * inverse_t);  // in (0, 1]; reads a before writing a
    sum += out[a];
  }
  const Real inverse_sum = 1 / sum;  // sum >= 1: the largest contributes exp(0)
  for (std::size_t a = 0; a < n; ++a) out[a] *= inverse_sum;
}

GibbsPolicy::GibbsPolicy(Index actions, Real temperature) : Policy(actions), temperature_(temperature) {
  require_positive("GibbsPolicy", "temperature", temperature);
}

void GibbsPolicy::compute(const Real* preferences, Real* probs) const noexcept {
  gibbs_probabilities(preferences, actions(), temperature_, probs);
}

}  // namespace horde
