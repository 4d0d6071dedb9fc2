// The environment interface, dm_env style. reset(seed) starts an episode and returns its first
// time step; step(action) returns the next one. The observation is a flat vector of named signals
// (signals() gives the name -> index table, fixed at construction), held in a buffer the
// environment owns and reuses: a step allocates nothing, and a returned TimeStep stays valid
// until the next reset() or step(). All randomness comes from one horde::Rng stream seeded by
// reset(seed), so a seed and a sequence of actions give the same time steps on every platform.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/environments/signal_table.h"
#include "core/environments/time_step.h"
#include "core/real.h"
#include "core/rng.h"

namespace horde {

class StateReader;  // core/horde/state_archive.h
class StateWriter;

class Environment {
 public:
  virtual ~Environment() = default;
  Environment(const Environment&) = delete;             // the time step points into this object
  Environment& operator=(const Environment&) = delete;

  // Seeds the random stream (Rng::stream(seed, name())) and starts an episode.
  const TimeStep& reset(std::uint64_t seed);
  // Starts a new episode, continuing the current random stream (throws std::logic_error before reset(seed)).
  const TimeStep& reset();
  // Takes action (in [0, num_actions()), else InvalidParameter) and returns the next time step.
  // After a last step it ignores the action and starts a new episode, as dm_env does.
  const TimeStep& step(Index action);

  const TimeStep& current() const noexcept { return time_step_; }        // the most recent time step
  const SignalTable& signals() const noexcept { return signals_; }       // observation layout
  std::size_t num_actions() const noexcept { return num_actions_; }      // discrete actions 0..n-1
  const std::string& name() const noexcept { return name_; }             // e.g. "mountain_car"
  std::size_t step_limit() const noexcept { return step_limit_; }        // 0: episodes end only at a terminal
  std::size_t episode_steps() const noexcept { return episode_steps_; }  // steps taken in this episode
  bool started() const noexcept { return started_; }                     // reset(seed) has been called

  // Checkpoints (core/horde/state_archive.h): the current time step, the random stream and
  // the subclass's state. CheckpointError when the environment cannot be checkpointed.
  void save(StateWriter& out) const;
  void load(StateReader& in);  // into an environment built with the same options
  virtual bool checkpointable() const noexcept { return false; }  // save() and load() work
  // True when a config may declare no demon (the environment then plays on its own, e.g. a
  // fixed soccer strategy): such a config compiles to no model.
  virtual bool plays_without_demons() const noexcept { return false; }
  // True when its time steps come from outside (the external environment): reset() and step()
  // throw, and a Horde built without an environment is fed through begin() and step(ts).
  virtual bool driven_from_outside() const noexcept { return false; }

 protected:
  // What one transition produced, besides the observation the subclass wrote.
  struct Outcome {
    double reward;    // reward for the transition
    double discount;  // the environment's gamma at the new state (0 at a terminal)
    bool terminal;    // the new state ends the episode
    bool truncated = false;  // the episode ends here without a terminal (e.g. a recorded cut)
  };

  // name: short identifier (also names the random stream); step_limit: 0 for none.
  Environment(std::string name, SignalTable signals, std::size_t num_actions, std::size_t step_limit);

  // Draws a start state and writes its observation (a subclass keeps its own state too).
  virtual void begin_episode(Rng& rng) = 0;
  // Applies a valid action to the state, writes the new observation and reports the outcome.
  virtual Outcome transition(Index action, Rng& rng) = 0;
  // The observation buffer a subclass writes, sized signals().size().
  double* observation() noexcept { return observation_.data(); }
  // The subclass's own state for save()/load(); the defaults throw CheckpointError.
  virtual void save_state(StateWriter& out) const;
  virtual void load_state(StateReader& in);

 private:
  std::string name_;
  SignalTable signals_;
  std::size_t num_actions_;
  std::size_t step_limit_;
  std::vector<double> observation_;  // sized once; time_step_.observation views it
  TimeStep time_step_;
  Rng rng_;
  std::size_t episode_steps_ = 0;
  bool started_ = false;             // reset(seed) has been called
};

}  // namespace horde
