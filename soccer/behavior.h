// What each agent does every cycle, from its own world model: who it believes the striker is,
// which role it holds (asking its team's RoleStrategy at decision times), and the body
// command of that role: striker play (shoot, clear, dribble), goalie, or walking to a target.
// Styles differ only in data (TeamSpec) and a switch here, no virtual call per player.
#pragma once

#include "soccer/agent_control.h"
#include "soccer/field.h"
#include "soccer/formation.h"
#include "soccer/game_state.h"
#include "soccer/params.h"
#include "soccer/player.h"
#include "soccer/referee.h"
#include "soccer/role_strategy.h"
#include "soccer/skills.h"
#include "soccer/striker.h"
#include "soccer/team.h"
#include "soccer/world_model.h"

namespace horde::soccer {

// What an agent may know of the game besides its world model (the referee's announcements).
struct GameView {
  const GameState* state = nullptr;     // for the agent's own body state (fallen) and the team size
  const RefereeState* referee = nullptr;  // play mode and score are announced to everyone
};

// The team an agent plays for.
struct TeamView {
  Side side = Side::kLeft;            // which side
  const TeamSpec* spec = nullptr;     // style and tactics
  RoleStrategy* strategy = nullptr;   // role assignment (kFormation)
};

// Decision making; holds only constants.
class Behavior {
 public:
  // Copies the constants and the components it plans with.
  Behavior(const SimParams& p, const Field& field, const Formation& formation, const Skills& skills,
           const StrikerCost& striker_cost);

  // The agent's cost as it will say it (computed before messages are composed).
  double striker_cost(const GameView& game, int g, const WorldModel& wm, const TeamSpec& team) const;
  // One cycle for agent g: striker belief, role (deciding if `decide_role`), body command.
  BodyCommand act(const GameView& game, const TeamView& team, int g, WorldModel& wm, AgentControl& ctl,
                  bool decide_role) const;
  // The role `strategy` would give agent g now, from its own beliefs, as decide() asks it
  // (the advice a learner may follow or be compared with; changes nothing).
  Role advise(const GameView& game, int g, const WorldModel& wm, const AgentControl& ctl, RoleStrategy& strategy) const;

 private:
  // Steps of act(): striker belief, role decision, striker play, targets and their constraints.
  int choose_striker(const GameView& game, const TeamView& team, int g, const WorldModel& wm, double own_cost) const;
  void decide(const GameView& game, const TeamView& team, int g, const WorldModel& wm, AgentControl& ctl) const;
  BodyCommand striker_play(const GameView& game, const TeamView& team, const WorldModel& wm, AgentControl& ctl,
                           bool goalie) const;
  BodyCommand kick_towards(const WorldModel& wm, AgentControl& ctl, double dir, double distance) const;
  Vec2 supporter_target(const GameView& game, const TeamView& team, int g, const WorldModel& wm, AgentControl& ctl) const;
  Vec2 marking_target(const GameView& game, const WorldModel& wm, int mark_index, double mark_distance) const;
  Vec2 constrain_for_play_mode(const GameView& game, Side side, Vec2 target, const WorldModel& wm) const;
  FormationInput formation_input(const WorldModel& wm, int cycle) const;
  RoleContext role_context(const GameView& game, int g, const WorldModel& wm, const RoleTargets& targets,
                           const AgentControl& ctl) const;
  bool pressed(const WorldModel& wm, int cycle, double radius) const;

  // Constants and planning components.
  SimParams p_;
  Field field_;
  Formation formation_;
  Skills skills_;
  StrikerCost cost_;
  int recent_cycles_;         // beliefs older than this are not trusted for decisions
  int message_timeout_cycles_;
};

}  // namespace horde::soccer
