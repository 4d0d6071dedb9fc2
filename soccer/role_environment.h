// The role-assignment learning environment (paper sections 4-5) as a small C++ API for the
// horde environment adapter, tests and benchmarks. The left team plays with external roles:
// every role_decision_cycles each of its agents that is neither the goalie nor (in its own
// belief) the striker must pick one of the 12 roles. Between decisions the environment
// gathers the reward pieces; goals are terminal (z = +-100); becoming the striker is a
// pseudo-termination (that agent does not learn until it takes a role again).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "soccer/game.h"
#include "soccer/match.h"
#include "soccer/reward.h"
#include "soccer/role_strategy.h"
#include "soccer/state_variables.h"

namespace horde::soccer {

// What the environment plays.
struct RoleEnvironmentConfig {
  std::string opponent = "marker";   // right team preset
  int team_size = 5;                 // players per side
  std::uint64_t seed = 1;            // run seed
  StateVariableConfig variables;     // which state variables each agent sees
  bool decide_on_striker_exit = false;  // an agent that stops being the striker decides at once, as the baselines do
};

// One learning agent at a decision point.
struct AgentStep {
  int slot = 0;                 // team slot (uniform number - 1)
  bool must_act = false;        // true: call act(slot, a) before advance()
  bool has_previous = false;    // a previous decision is being closed: reward/z/flags valid
  double reward = 0;            // reward of the closed interval
  RewardPieces pieces;          // its parts
  double z = 0;                 // terminal outcome (goal) or 0
  bool terminal = false;        // the interval ended with a goal
  bool pseudo_terminal = false; // the agent became the striker
  int hand_tuned_action = 0;    // the action (kChoosable index) the hand-tuned assignment gives it now (0 unless must_act)
  int variable_count = 0;       // entries of `state` in use
  std::array<double, kMaxStateVariables> state{};  // state variables now
};

// A game with externally chosen roles for the left team.
class RoleEnvironment {
 public:
  // Validates the state variables and starts game 0.
  RoleEnvironment(const SimParams& params, const RoleEnvironmentConfig& config);
  // Out of line: the game is held by unique_ptr.
  ~RoleEnvironment();

  // Starts game `game_index` of the series (its own random streams).
  void start_game(std::uint64_t game_index);
  // The same against another opponent preset (series played round robin).
  void start_game(std::uint64_t game_index, const std::string& opponent);
  // Runs to the next decision point or goal (or, with decide_on_striker_exit, to a cycle where
  // an agent stopped being the striker: then agents() holds only those agents); false once the
  // game is over (after closing all open decisions, which then appear in agents() with
  // terminal = false).
  bool advance();
  // Every learning agent of the left team at this point (slots 1..n-1; slot 0 in 1v1 is excluded).
  const std::vector<AgentStep>& agents() const { return agents_; }
  // The role (action 0..11 = kChoosable) that `slot` takes now.
  void act(int slot, int action);
  // The game being played.
  const Game& game() const { return *game_; }

 private:
  // Builds agents() at a decision point or goal; striker belief of a slot.
  void close_and_open(bool goal, bool scored);
  bool believes_striker(int slot) const;
  // Remembers who believes itself striker now; true if an agent stopped being it since the last call.
  bool striker_left();
  // Closes (if open) and opens the decision of agent `slot` into agents_.
  void close_and_open_agent(int slot, bool goal, bool scored);

  // Set-up and the game in progress.
  SimParams params_;
  RoleEnvironmentConfig config_;
  std::unique_ptr<Game> game_;
  HandTunedRoles hand_tuned_;                    // the advice of AgentStep::hand_tuned_action
  std::vector<AgentStep> agents_;
  std::array<bool, kMaxTeamSize> open_{};        // a decision awaits its reward
  std::array<double, kMaxTeamSize> start_x_{};   // ball x when it was taken
  std::array<int, kMaxTeamSize> start_cycle_{};  // cycle when it was taken
  int stopped_at_ = -1;                          // decision cycle already reported
  std::array<bool, kMaxTeamSize> striker_{};     // believed striker after the last cycle (decide_on_striker_exit)
  std::array<bool, kMaxTeamSize> left_striker_{};  // stopped being it in the last cycle
};

}  // namespace horde::soccer
