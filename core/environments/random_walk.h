// The random walk of Sutton & Barto (2nd ed., example 6.2), used for the off-policy checks of
// ALGORITHMS.md: a chain of `states` non-terminal states between two terminals, two actions
// (left, right), reward 1 for stepping into the right terminal and 0 otherwise, start in the
// middle. The environment is deterministic given the action; the policies that make it a
// random walk (target: left with probability 0.3; behaviour: 0.5) belong to the agent.
//
// Observation: one signal, "state": 0 is the left terminal, 1..states the chain, states + 1 the
// right terminal, so tabular features can use it directly as an index.
#pragma once

#include <cstddef>

#include "core/environments/environment.h"
#include "core/environments/known_dynamics.h"

namespace horde {

struct RandomWalkOptions {
  std::size_t states = 5;  // non-terminal states (>= 1)
  std::size_t start = 0;   // start state in 1..states; 0 means the middle, (states + 1) / 2
  double right_reward = 1; // reward for stepping into the right terminal
  double left_reward = 0;  // reward for stepping into the left terminal
};

class RandomWalk : public Environment, public KnownDynamics {
 public:
  static constexpr Index kLeft = 0;   // action: move one state left
  static constexpr Index kRight = 1;  // action: move one state right

  explicit RandomWalk(const RandomWalkOptions& options = {});
  bool checkpointable() const noexcept override { return true; }  // save() and load() work

  std::size_t states() const noexcept { return options_.states; }  // non-terminal states
  std::size_t start() const noexcept { return start_; }            // start state, 1..states
  std::size_t state() const noexcept { return state_; }            // current state, 0..states + 1

  // Known dynamics: known state k is chain state k + 1.
  std::size_t known_states() const noexcept override { return options_.states; }
  void observe_state(std::size_t state, std::span<double> signals) const override;
  std::vector<KnownOutcome> outcomes(std::size_t state, Index action) const override;

 private:
  void begin_episode(Rng& rng) override;
  Outcome transition(Index action, Rng& rng) override;
  void save_state(StateWriter& out) const override;  // the position (see Environment::save)
  void load_state(StateReader& in) override;

  RandomWalkOptions options_;
  std::size_t start_;      // resolved start state
  std::size_t state_ = 0;  // 0 and states + 1 are the terminals
};

}  // namespace horde
