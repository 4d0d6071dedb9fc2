#include "soccer/role_environment.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "soccer/team.h"

namespace horde::soccer {

RoleEnvironment::RoleEnvironment(const SimParams& params, const RoleEnvironmentConfig& config)
    : params_(params), config_(config) {
  validate_state_variables(config.variables, config.team_size);
  start_game(0);
}

RoleEnvironment::~RoleEnvironment() = default;

void RoleEnvironment::start_game(std::uint64_t game_index, const std::string& opponent) {
  config_.opponent = opponent;
  start_game(game_index);
}

void RoleEnvironment::start_game(std::uint64_t game_index) {
  GameOptions options;
  options.team_size = config_.team_size;
  options.seed = config_.seed;
  options.game_index = game_index;
  game_ = std::make_unique<Game>(params_, team_preset("learner"), team_preset(config_.opponent), options);
  open_.fill(false);
  striker_.fill(false);
  left_striker_.fill(false);
  stopped_at_ = -1;
  agents_.clear();
}

bool RoleEnvironment::believes_striker(int slot) const {
  const int g = player_index(Side::kLeft, slot);
  return game_->world_model(g).striker == slot || game_->control(g).role == Role::kSK;
}

void RoleEnvironment::close_and_open_agent(int k, bool goal, bool scored) {
  const GameState& s = game_->state();
  const int g = player_index(Side::kLeft, k);
  const double r2 = params_.reward.crowd_radius * params_.reward.crowd_radius;
  AgentStep a;
  a.slot = k;
  const bool striker = believes_striker(k);
  if (open_[k]) {
    a.has_previous = true;
    a.pieces.ball_dx = s.ball.pos.x - start_x_[k];
    a.pieces.cycles = s.cycle - start_cycle_[k];
    for (int j = 0; j < s.team_size; ++j)
      if (j != k && norm2(s.body(Side::kLeft, j).pos - s.bodies[g].pos) < r2) a.pieces.crowded = true;
    a.reward = a.pieces.reward(params_.reward);
    a.terminal = goal;
    if (goal) a.z = goal_outcome(params_.reward, scored);
    a.pseudo_terminal = !goal && striker;
    open_[k] = false;
  }
  a.must_act = !goal && !game_->over() && !striker;
  if (a.must_act) a.hand_tuned_action = std::max(0, action_of(game_->advised_role(g, hand_tuned_)));
  a.variable_count = extract_state_variables(*game_, g, config_.variables, a.state.data());
  if (a.has_previous || a.must_act) agents_.push_back(a);
}

void RoleEnvironment::close_and_open(bool goal, bool scored) {
  agents_.clear();
  const int n = game_->state().team_size;
  if (n == 1) return;
  for (int k = 1; k < n; ++k) close_and_open_agent(k, goal, scored);
}

bool RoleEnvironment::striker_left() {
  bool any = false;
  for (int k = 1; k < config_.team_size; ++k) {
    const bool now = believes_striker(k);
    left_striker_[k] = striker_[k] && !now;
    any = any || left_striker_[k];
    striker_[k] = now;
  }
  return any;
}

bool RoleEnvironment::advance() {
  while (!game_->over()) {
    if (game_->decision_cycle() && stopped_at_ != game_->state().cycle) {
      stopped_at_ = game_->state().cycle;
      close_and_open(false, false);
      return true;
    }
    game_->step();
    const bool left = config_.decide_on_striker_exit && striker_left();
    const RefereeEvent e = game_->last_event();
    if (e != RefereeEvent::kNone) {
      close_and_open(true, e == RefereeEvent::kGoalLeft);
      if (!agents_.empty()) return true;
    }
    // The decision point of the coming cycle serves an agent that just stopped being the striker.
    if (left && !game_->over() && !game_->decision_cycle()) {
      agents_.clear();
      for (int k = 1; k < config_.team_size; ++k)
        if (left_striker_[k]) close_and_open_agent(k, false, false);
      if (!agents_.empty()) return true;
    }
  }
  close_and_open(false, false);
  return false;
}

void RoleEnvironment::act(int slot, int action) {
  if (action < 0 || action >= kChoosableRoles)
    throw std::invalid_argument("RoleEnvironment::act: action = " + std::to_string(action) + ": expected 0..11");
  if (slot < 1 || slot >= config_.team_size)
    throw std::invalid_argument("RoleEnvironment::act: slot = " + std::to_string(slot) + ": expected a field player");
  static_cast<ExternalRoles&>(game_->strategy(Side::kLeft)).set_role(slot, kChoosable[action]);
  // Between decision points the behaviour does not ask the strategy again: set the role itself.
  if (config_.decide_on_striker_exit) game_->assign_field_role(player_index(Side::kLeft, slot), kChoosable[action]);
  open_[slot] = true;
  start_x_[slot] = game_->state().ball.pos.x;
  start_cycle_[slot] = game_->state().cycle;
}

}  // namespace horde::soccer
