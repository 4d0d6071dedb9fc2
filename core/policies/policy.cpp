#include "core/policies/policy.h"

#include "core/check.h"
#include "core/learners/checks.h"

namespace horde {

Policy::Policy(Index actions) : actions_(actions) { require_at_least_one("Policy", "actions", actions); }

void Policy::probabilities(std::span<const Real> preferences, std::span<Real> probs) const {
  require_size("Policy::probabilities", "preferences", preferences.size(), actions_);
  require_size("Policy::probabilities", "probs", probs.size(), actions_);
  compute(preferences.data(), probs.data());
}

Index Policy::sample(std::span<const Real> preferences, std::span<Real> probs, Rng& rng) const {
  probabilities(preferences, probs);
  return static_cast<Index>(rng.categorical(probs.data(), probs.size()));
}

}  // namespace horde
