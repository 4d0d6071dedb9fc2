// The `soccer_roles` environment type: the paper's role-assignment experiment (sections 4-6)
// declared like any other environment, so that `check`, `list`, `print-config`, `diff` and
// overrides work on it. Its parameters are the series (team size, opponents played round
// robin by game index, games, the team's strategy), the state variables each agent sees and
// every simulator parameter (`sim.ball.roll_tau`, ...). Its signals are one learning agent's
// view at a decision point: the state variables (ranges declared, so a tile coder needs none),
// the reward pieces of the interval just closed, the goal flags, becoming the striker, the
// agent's slot and the game index; its 12 actions are the choosable roles.
//
// Many agents learn in one game, so the environment is not stepped by one Horde: the series
// driver (soccer/role_series.h) plays the games and feeds each agent's Horde its own steps.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/environments/environment.h"
#include "soccer/params.h"
#include "soccer/state_variables.h"

namespace horde::soccer {

// Everything a series of role-assignment games is played with.
struct RoleSeriesConfig {
  SimParams sim;                       // every simulator parameter
  int team_size = 3;                   // players per side, 2..11 for learning, 1..11 otherwise
  std::vector<std::string> opponents = {"marker"};  // right team presets, round robin by game index
  int games = 200;                     // games in the series
  std::string team = "learner";        // our side: learner (the config's demons) or a fixed strategy
  StateVariableConfig variables;       // which state variables each agent sees
  bool parameter_sharing = false;      // one set of weights for all learning agents (role_series.h); false: independent
  bool decide_on_striker_exit = false; // an agent that stops being the striker takes a role at once (not at the next 2 s point)
  // The opponent of game `index`.
  const std::string& opponent(std::uint64_t index) const { return opponents[index % opponents.size()]; }
  bool learning() const { return team == "learner"; }  // the config's demons choose the roles
};

// Offsets of the signals that follow the state variables (soccer_signal_names order).
enum class AgentSignal : int {
  ball_dx,         // change of the ball's x over the closed interval (team frame)
  cycles,          // cycles in the closed interval
  crowded,         // 1 if a teammate stood within reward.crowd_radius at its end
  goal_for,        // 1 if the interval ended with our goal
  goal_against,    // 1 if it ended with theirs
  became_striker,  // 1 if the agent became the striker (a pseudo-termination)
  slot,            // the agent's team slot (uniform number - 1)
  game,            // the game index in the series
  hand_tuned_role, // the action (0..11) the hand-tuned assignment gives the agent now, from its beliefs
  count
};

// The signal names of one agent: the state variables, then the AgentSignal ones.
std::vector<std::string> soccer_signal_names(const StateVariableConfig& variables);

// The environment type's declaration: signals with their ranges and 12 actions. It is played
// by the series driver; its own reset()/step() throw std::logic_error saying so.
class SoccerRolesEnvironment final : public Environment {
 public:
  // Validates the config (std::invalid_argument naming the parameter).
  explicit SoccerRolesEnvironment(RoleSeriesConfig config);
  const RoleSeriesConfig& config() const noexcept { return config_; }
  std::size_t state_variables() const noexcept { return state_variables_; }  // first AgentSignal slot
  bool plays_without_demons() const noexcept override { return !config_.learning(); }  // a fixed strategy

 protected:
  void begin_episode(Rng& rng) override;
  Outcome transition(Index action, Rng& rng) override;

 private:
  RoleSeriesConfig config_;
  std::size_t state_variables_;
};

// Adds `soccer_roles` to the environment types (once; later calls do nothing).
void register_soccer_environments();

}  // namespace horde::soccer
