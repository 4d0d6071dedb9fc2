// The series driver of the `soccer_roles` environment: plays the games of a series and feeds
// each learning agent's Horde its own stream of decisions (paper sections 4-6, DESIGN.md
// "Many agents in one game"). One immutable HordeModel; one Horde per learning agent (slots
// 1..n-1: the goalie does not learn), with its own weights, traces, monitors and behaviour
// stream seeded from (run seed, slot).
//
// An agent's episode is a run of decisions: a decision it takes after none is open is a first
// step; closing one and taking the next is a mid step; a goal closes it as terminal (discount
// 0; z from the goal_for/goal_against signals); becoming the striker is a pseudo-termination
// (discount 0, the trace cut, no learning until it takes a role again); the end of a game
// closes it as a cut (last step, discount kept). Weights persist across the games of a
// series; traces restart with each game's first decision. Agents learn in parallel; results
// do not depend on the thread count.
//
// Parameter sharing (`environment.parameter_sharing: true`; the paper's agents learn
// independently, the default): every agent's Horde learns into ONE set of weights (the first
// agent's: θ, w, an actor's u, the prediction banks' rows; Horde::share_weights_of), while
// each keeps its own traces (with their sums such as eᵀw), monitors, behaviour stream and
// last features. The updates are exact and sequential: at a decision point the deciding
// agents take their turns one after the other in slot order (whatever the thread count); a
// turn starts by recomputing what the agent keeps over the weights (Horde::begin_turn: eᵀw
// over the w the others changed) and ends by applying every update still pending in its lazy
// trace (Horde::end_turn, O(|e|) per learner; for a bank of predictions one eager pass over its
// trace rows, the cost docs/PERFORMANCE.md measures), so that the
// next agent reads exact weights, including this agent's update of the same decision point.
// An agent's next action is chosen in its turn, after its own update and before the later
// agents'. A checkpoint holds the shared weights with every agent's state (written by each
// agent; they are the same values, and loading them again is harmless).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/horde/horde.h"
#include "core/horde/model.h"
#include "core/horde/thread_pool.h"
#include "soccer/role_environment.h"
#include "soccer/soccer_roles.h"

namespace horde::soccer {

// One game of a series, from our side's view (a row of games.csv).
struct GameRecord {
  std::uint64_t game = 0;       // game index in the series
  std::string opponent;         // right team preset
  int goals_for = 0;            // our goals
  int goals_against = 0;        // theirs
  int cycles = 0;               // cycles played
  int striker_changes = 0;      // times a learning agent became the striker
  int decisions = 0;            // role decisions taken by the learning agents
  int difference() const { return goals_for - goals_against; }
  // "win", "draw" or "loss".
  const char* result() const { return difference() > 0 ? "win" : difference() == 0 ? "draw" : "loss"; }
};

// Plays game `index` with a fixed strategy (config.team, not "learner") against config.opponent(index).
GameRecord play_fixed_game(const RoleSeriesConfig& config, const std::string& team, std::uint64_t seed,
                           std::uint64_t index);

class RoleSeries {
 public:
  // A learning series: model compiled against env's signals (both must outlive this);
  // threads: agents learning at once.
  RoleSeries(const SoccerRolesEnvironment& env, const HordeModel& model, std::uint64_t seed, std::size_t threads = 1);
  ~RoleSeries();

  // Plays game `index` of the series, every learning agent learning from its decisions.
  GameRecord play(std::uint64_t index);
  // Plays game `index` with the learned policies frozen: each agent takes the role its
  // behaviour finds most likely (no exploration, no learning; Horde::most_likely_action).
  GameRecord play_frozen(std::uint64_t index);
  // The policy play_frozen plays (an index into the model's policies; default: the behaviour).
  void set_frozen_policy(Index policy) { frozen_policy_ = policy; }

  // Called with every time step an agent's Horde is handed (decision point p counts from 0 in
  // each game), before the Hordes learn from them; for tests and tools. Null: none.
  using StepObserver = std::function<void(std::uint64_t point, std::size_t agent, const TimeStep& step)>;
  void set_observer(StepObserver observer) { observer_ = std::move(observer); }
  // Called for each agent whose Horde has just begun an episode or learned from a step (in
  // agent order, after the parallel part): where a run records each agent's experience.
  using LearnedObserver = std::function<void(std::size_t agent, const Horde& horde)>;
  void set_learned_observer(LearnedObserver observer) { learned_ = std::move(observer); }
  // RUPEE for every demon of every agent (Horde::monitor_rupee).
  void monitor_rupee() {
    for (auto& h : hordes_) h->monitor_rupee();
  }
  std::size_t agents() const noexcept { return hordes_.size(); }          // learning agents
  int slot(std::size_t agent) const noexcept { return static_cast<int>(agent) + 1; }  // its team slot
  const Horde& horde(std::size_t agent) const { return *hordes_.at(agent); }
  // Checkpoints at game boundaries: every agent's Horde (the games are seeded by index, so no
  // simulator state is needed).
  void save(StateWriter& out) const;
  void load(StateReader& in);
  // One agent's Horde from a Horde saved on its own (Horde::save, as a plain run's checkpoint
  // begins, e.g. an offline replay of the agent's experience): the Horde's part is read, an
  // environment's state after it is not. The saved Horde must come from the same model.
  // Meaningless with parameter sharing (the agents' weights are one set): std::logic_error.
  void load_agent(std::size_t agent, StateReader& in);

 private:
  void observe(const AgentStep& step, std::uint64_t game, std::vector<double>& out) const;
  void learn(const AgentStep& step);  // the agent's Horde begins or steps on its time step
  GameRecord play(std::uint64_t index, bool learning);

  const SoccerRolesEnvironment& env_;
  const HordeModel& model_;
  std::uint64_t seed_;
  ThreadPool pool_;
  RoleEnvironment game_;
  std::vector<std::unique_ptr<Horde>> hordes_;  // per learning agent; with sharing, hordes_[0] owns the weights
  std::vector<std::vector<double>> observations_;  // per agent, the signals of its time step
  std::vector<TimeStep> steps_;                    // per agent at this decision point
  std::vector<const AgentStep*> deciding_;         // the agents reported at this point
  StepObserver observer_;
  LearnedObserver learned_;
  Index frozen_policy_ = kNone;                    // play_frozen's policy (kNone: the behaviour)
};

}  // namespace horde::soccer
