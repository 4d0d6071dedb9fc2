// An environment whose dynamics are known in closed form, so that the true answer of a
// prediction question can be computed and a demon's error to it measured (the ground truth of
// a learning curve; apps/horde/value_error.h). It lists its non-terminal states, the signals
// observed in each, and each action's outcomes.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "core/sparse_vector.h"

namespace horde {

// One outcome of taking an action in a known state.
struct KnownOutcome {
  double probability = 1;           // of this outcome
  std::optional<std::size_t> next;  // the next known state; none: the episode ends
  double reward = 0;                // the environment's reward for the transition
};

class KnownDynamics {
 public:
  virtual ~KnownDynamics() = default;
  virtual std::size_t known_states() const noexcept = 0;                          // non-terminal states
  virtual void observe_state(std::size_t state, std::span<double> signals) const = 0;  // its signals (env's slots)
  virtual std::vector<KnownOutcome> outcomes(std::size_t state, Index action) const = 0;  // summing to 1
};

}  // namespace horde
