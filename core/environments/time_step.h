// What an environment returns from reset() and step(), dm_env style: the step type, the
// reward, the environment's discount and the observation.
#pragma once

#include <cstdint>
#include <span>

namespace horde {

enum class StepType : std::uint8_t {
  first,  // returned by reset(): no reward yet, no action taken
  mid,    // an ordinary step inside an episode
  last,   // the episode ended: at a terminal (discount 0) or cut by a step limit (discount kept)
};

struct TimeStep {
  StepType type = StepType::first;     // where this step sits in its episode
  double reward = 0;                   // reward for the transition into this step; 0 on a first step
  // The environment's gamma for this step: 1 in mid-episode for episodic tasks, 0 at a terminal,
  // the task's own gamma (e.g. 0.99 for Baird's) for continuing tasks. A step limit ends the
  // episode without changing it, so learners keep bootstrapping through a cut (time-limit) end.
  double discount = 1;
  std::span<const double> observation; // signal values in SignalTable order; owned by the environment

  bool first() const noexcept { return type == StepType::first; }  // start of an episode
  bool mid() const noexcept { return type == StepType::mid; }      // inside an episode
  bool last() const noexcept { return type == StepType::last; }    // end of an episode (terminal or cut)
  bool terminal() const noexcept { return last() && discount == 0; }  // ended in a terminal state
};

}  // namespace horde
