// A policy over n discrete actions: from the action preferences (or values) of one state it
// gives π(a|s) for every a into a caller buffer, and samples an action with a seeded Rng.
// One virtual call per decision, none per feature; no allocation.
#pragma once

#include <cstddef>
#include <span>

#include "core/real.h"
#include "core/rng.h"

namespace horde {

class Policy {
 public:
  virtual ~Policy() = default;

  Index actions() const noexcept { return actions_; }  // n
  // probs[a] = π(a|s) for the preferences (values) of state s; both spans of size n.
  // InvalidParameter on a size mismatch; NaN preferences give NaN probabilities.
  void probabilities(std::span<const Real> preferences, std::span<Real> probs) const;
  // Fills probs as probabilities() and returns A ~ π(·|s). Consumes exactly one rng.uniform()
  // for every policy (even deterministic ones), so swapping policies keeps streams aligned.
  Index sample(std::span<const Real> preferences, std::span<Real> probs, Rng& rng) const;

 protected:
  explicit Policy(Index actions);  // InvalidParameter unless actions >= 1
  // The policy itself: preferences and probs both hold n = actions() entries.
  virtual void compute(const Real* preferences, Real* probs) const noexcept = 0;

 private:
  Index actions_;
};

}  // namespace horde
