#include "soccer/behavior.h"

#include <algorithm>
#include <cmath>

namespace horde::soccer {

Behavior::Behavior(const SimParams& p, const Field& field, const Formation& formation, const Skills& skills,
                   const StrikerCost& striker_cost)
    : p_(p),
      field_(field),
      formation_(formation),
      skills_(skills),
      cost_(striker_cost),
      recent_cycles_(static_cast<int>(std::lround(3.0 / p.clock.cycle_seconds))),
      message_timeout_cycles_(static_cast<int>(std::lround(p.communication.message_timeout_seconds / p.clock.cycle_seconds))) {}

double Behavior::striker_cost(const GameView& game, int g, const WorldModel& wm, const TeamSpec& team) const {
  const PlayerBody& body = game.state->bodies[g];
  if (team.tactics.greedy) return norm(wm.ball.pos - wm.self_pos) + (body.fallen() ? 1.0 : 0.0);
  return cost_.cost(wm, body.fallen(), game.state->cycle, recent_cycles_);
}

bool Behavior::pressed(const WorldModel& wm, int cycle, double radius) const {
  for (const OpponentBelief& o : wm.opponents)
    if (cycle - o.seen_cycle <= recent_cycles_ && norm2(o.pos - wm.ball.pos) < radius * radius) return true;
  return false;
}

int Behavior::choose_striker(const GameView& game, const TeamView& team, int g, const WorldModel& wm,
                             double own_cost) const {
  const GameState& state = *game.state;
  const int self = team_slot(g);
  if (state.team_size == 1) return 0;
  const bool greedy = team.spec->tactics.greedy;
  double costs[kMaxTeamSize];
  bool available[kMaxTeamSize];
  for (int k = 0; k < state.team_size; ++k) {
    available[k] = k != 0;  // the goalie has its own striker role (GKSK)
    if (!available[k]) continue;
    const TeammateBelief& m = wm.mates[k];
    if (k == self) {
      costs[k] = own_cost;
    } else if (greedy) {
      available[k] = state.cycle - m.pos_cycle <= message_timeout_cycles_;
      costs[k] = norm(m.pos - wm.ball.pos);
    } else {
      available[k] = state.cycle - m.heard_cycle <= message_timeout_cycles_;
      costs[k] = m.striker_cost;
    }
  }
  const double hysteresis = greedy ? 0.0 : p_.striker.hysteresis_seconds * team.spec->hysteresis_scale;
  return select_striker(costs, available, state.team_size, wm.striker, hysteresis);
}

FormationInput Behavior::formation_input(const WorldModel& wm, int cycle) const {
  FormationInput in;
  in.ball = wm.ball.pos;
  double best = 1e300;
  for (const OpponentBelief& o : wm.opponents) {
    if (cycle - o.seen_cycle > recent_cycles_) continue;
    const double d2 = norm2(o.pos - wm.self_pos);
    if (d2 < best) {
      best = d2;
      in.block_opponent = o.pos;
      in.has_block_opponent = true;
    }
  }
  return in;
}

RoleContext Behavior::role_context(const GameView& game, int g, const WorldModel& wm, const RoleTargets& targets,
                                   const AgentControl& ctl) const {
  RoleContext ctx;
  ctx.self = team_slot(g);
  ctx.team_size = game.state->team_size;
  ctx.striker = wm.striker;
  ctx.has_goalie = ctx.team_size >= 2;
  for (int k = 0; k < ctx.team_size; ++k) ctx.positions[k] = k == ctx.self ? wm.self_pos : wm.mates[k].pos;
  ctx.targets = &targets;
  ctx.cycle = game.state->cycle;
  ctx.previous = ctl.field_role;
  return ctx;
}

Vec2 Behavior::marking_target(const GameView& game, const WorldModel& wm, int mark_index, double mark_distance) const {
  const int cycle = game.state->cycle;
  const FormationInput in = formation_input(wm, cycle);
  if (mark_index == 0) return formation_.target(Role::kBM, in);
  // Known opponents by danger (closest to our goal first), leaving out the one at the ball.
  const Vec2 home = field_.home_goal();
  int nearest_ball = -1;
  double nearest_d2 = 1e300;
  int order[kMaxTeamSize];
  double danger[kMaxTeamSize];
  int n = 0;
  for (int k = 0; k < game.state->team_size; ++k) {
    const OpponentBelief& o = wm.opponents[k];
    if (cycle - o.seen_cycle > 2 * recent_cycles_) continue;
    const double db = norm2(o.pos - wm.ball.pos);
    if (db < nearest_d2) {
      nearest_d2 = db;
      nearest_ball = k;
    }
    order[n] = k;
    danger[n] = norm2(o.pos - home);
    ++n;
  }
  int m = 0;
  for (int i = 0; i < n; ++i) {  // insertion sort by danger, skipping the ball carrier
    if (order[i] == nearest_ball) continue;
    int j = m++;
    const int k = order[i];
    const double d = danger[i];
    while (j > 0 && danger[j - 1] > d) {
      order[j] = order[j - 1];
      danger[j] = danger[j - 1];
      --j;
    }
    order[j] = k;
    danger[j] = d;
  }
  if (mark_index - 1 >= m) return formation_.target(kRolePriority[mark_index % kChoosableRoles], in);
  const Vec2 opp = wm.opponents[order[mark_index - 1]].pos;
  return field_.clamp_inside(opp + unit(home - opp) * mark_distance, p_.formation.field_margin);
}

Role Behavior::advise(const GameView& game, int g, const WorldModel& wm, const AgentControl& ctl,
                      RoleStrategy& strategy) const {
  const RoleTargets targets = formation_.targets(formation_input(wm, game.state->cycle));
  return strategy.choose(role_context(game, g, wm, targets, ctl));
}

void Behavior::decide(const GameView& game, const TeamView& team, int g, const WorldModel& wm, AgentControl& ctl) const {
  const TeamSpec& spec = *team.spec;
  const int cycle = game.state->cycle;
  if (spec.style == TeamStyle::kFormation) {
    const RoleTargets targets = formation_.targets(formation_input(wm, cycle));
    ctl.field_role = team.strategy->choose(role_context(game, g, wm, targets, ctl));
    return;
  }
  if (spec.style == TeamStyle::kMarker) {
    // Priority targets (cover, then marks), each to the nearest supporter still free.
    const RoleTargets targets{};
    const RoleContext ctx = role_context(game, g, wm, targets, ctl);
    int slots[kMaxTeamSize];
    const int m = supporter_slots(ctx, slots);
    bool taken[kMaxTeamSize] = {};
    ctl.mark_index = 0;
    for (int i = 0; i < m; ++i) {
      const Vec2 t = marking_target(game, wm, i, spec.mark_distance);
      int nearest = 0;
      double best = 1e300;
      for (int a = 0; a < m; ++a) {
        if (taken[a]) continue;
        const double d2 = norm2(ctx.positions[slots[a]] - t);
        if (d2 < best) {
          best = d2;
          nearest = a;
        }
      }
      taken[nearest] = true;
      if (slots[nearest] == ctx.self) {
        ctl.mark_index = i;
        break;
      }
    }
    ctl.field_role = ctl.mark_index == 0 ? Role::kBM : Role::kEX1M;
    return;
  }
  ctl.field_role = Role::kWM;  // dribbler supporters: fixed offsets, shown as WM
}

Vec2 Behavior::constrain_for_play_mode(const GameView& game, Side side, Vec2 target, const WorldModel& wm) const {
  const RefereeState& ref = *game.referee;
  if (ref.mode == PlayMode::kKickOff) {
    target.x = std::min(target.x, -p_.player.radius - 0.1);
    if (ref.taker != side) target = Formation::keep_clear(target, {0, 0}, p_.field.centre_circle_radius + 0.4);
  } else if (is_set_piece(ref.mode) && ref.taker != side) {
    target = Formation::keep_clear(target, wm.ball.pos, p_.referee.free_kick_distance + 0.3);
  }
  return target;
}

Vec2 Behavior::supporter_target(const GameView& game, const TeamView& team, int g, const WorldModel& wm,
                                AgentControl& ctl) const {
  const TeamSpec& spec = *team.spec;
  const int self = team_slot(g);
  Vec2 t;
  if (spec.style == TeamStyle::kMarker) {
    t = marking_target(game, wm, ctl.mark_index, spec.mark_distance);
  } else if (spec.style == TeamStyle::kDribbler) {
    t = field_.clamp_inside(wm.ball.pos + spec.offsets[(self + kMaxTeamSize - 1) % kMaxTeamSize], p_.formation.field_margin);
    t.x = std::max(t.x, -field_.half_length + p_.formation.goal_line_margin);
  } else {
    t = formation_.target(ctl.field_role, formation_input(wm, game.state->cycle));
    Vec2 others[kMaxTeamSize];
    int n = 0;
    const int cycle = game.state->cycle;
    for (int k = game.state->team_size >= 2 ? 1 : 0; k < game.state->team_size; ++k)
      if (k != self && cycle - wm.mates[k].pos_cycle <= recent_cycles_) others[n++] = wm.mates[k].pos;
    t = formation_.resolve_conflict(t, wm.self_pos, others, n, wm.ball.pos);
  }
  return constrain_for_play_mode(game, team.side, t, wm);
}

BodyCommand Behavior::kick_towards(const WorldModel& wm, AgentControl& ctl, double dir, double distance) const {
  if (skills_.ready_to_kick(wm, dir)) {
    ctl.kick_dir = dir;
    ctl.kick_distance = distance;
    ctl.kick_cycles_left = p_.skills.kick_align_cycles;
    if (ctl.kick_cycles_left == 0) ctl.kick_now = true;
    return {};
  }
  return skills_.approach_ball(wm, dir, p_.player.forward_speed);
}

BodyCommand Behavior::striker_play(const GameView& game, const TeamView& team, const WorldModel& wm, AgentControl& ctl,
                                   bool goalie) const {
  const RefereeState& ref = *game.referee;
  const StrikerTactics& tactics = team.spec->tactics;
  const Vec2 ball = wm.ball.pos;
  ctl.target = ball;
  if (ctl.kick_cycles_left > 0) {
    if (--ctl.kick_cycles_left == 0) ctl.kick_now = true;
    return {};
  }
  if (ref.mode == PlayMode::kGoalPause) return {};
  const Vec2 home = field_.home_goal();
  if (is_set_piece(ref.mode) && ref.taker != team.side) {
    // Opponents' set piece: wait goal-side of the ball, outside the free-kick distance.
    const double keep = (ref.mode == PlayMode::kKickOff ? p_.field.centre_circle_radius : p_.referee.free_kick_distance) + 0.4;
    Vec2 t = ball + unit(home - ball) * keep;
    if (ref.mode == PlayMode::kKickOff) t.x = std::min(t.x, -keep);
    ctl.target = t;
    return skills_.walk_to_facing(wm, t, ball, p_.player.forward_speed);
  }
  if (goalie) return kick_towards(wm, ctl, angle_of(ball - home), tactics.clear_distance);

  const Vec2 goal = field_.opponent_goal();
  // Aim away from where the opposing goalie is believed to be.
  double aim_y = 0;
  const OpponentBelief& keeper = wm.opponents[0];
  if (game.state->team_size >= 2 && game.state->cycle - keeper.seen_cycle <= recent_cycles_)
    aim_y = (keeper.pos.y > 0 ? -1.0 : 1.0) * tactics.aim_spread * field_.half_goal_width;
  const Vec2 aim{goal.x, aim_y};
  const double to_goal = distance(ball, aim);
  const double shot_dir = angle_of(aim - ball);
  if (is_set_piece(ref.mode)) return kick_towards(wm, ctl, shot_dir, tactics.set_piece_distance);
  if (to_goal <= tactics.shoot_range) return kick_towards(wm, ctl, shot_dir, to_goal + tactics.shoot_extra);
  if (tactics.kick_when_pressed && pressed(wm, game.state->cycle, tactics.pressure_radius))
    return kick_towards(wm, ctl, shot_dir, tactics.clear_distance);
  ctl.dribbling = true;
  return skills_.dribble(wm, angle_of(goal - ball));
}

BodyCommand Behavior::act(const GameView& game, const TeamView& team, int g, WorldModel& wm, AgentControl& ctl,
                          bool decide_role) const {
  const GameState& state = *game.state;
  const RefereeState& ref = *game.referee;
  ctl.kick_now = false;
  ctl.dribbling = false;
  const int self = team_slot(g);
  const bool fallen = state.bodies[g].fallen();
  if (fallen) ctl.kick_cycles_left = 0;
  if (ref.mode == PlayMode::kGameOver) return {};

  if (Referee::is_goalie(g, state)) {
    ctl.role = formation_.goalie_should_strike(wm.ball.pos) && ref.mode != PlayMode::kGoalPause ? Role::kGKSK : Role::kGK;
    if (ctl.role == Role::kGKSK && !fallen) return striker_play(game, team, wm, ctl, true);
    ctl.kick_cycles_left = 0;
    ctl.target = formation_.target(Role::kGK, formation_input(wm, state.cycle));
    return fallen ? BodyCommand{} : skills_.walk_to_facing(wm, ctl.target, wm.ball.pos, p_.player.forward_speed);
  }

  const bool swarm = team.spec->style == TeamStyle::kSwarm;
  wm.striker = swarm ? self : choose_striker(game, team, g, wm, ctl.own_cost);
  const bool striker = wm.striker == self;
  if (striker) {
    ctl.role = Role::kSK;
    ctl.was_striker = true;
    return fallen ? BodyCommand{} : striker_play(game, team, wm, ctl, false);
  }
  ctl.kick_cycles_left = 0;
  if (decide_role || ctl.was_striker) decide(game, team, g, wm, ctl);
  ctl.was_striker = false;
  ctl.role = ctl.field_role;
  ctl.target = supporter_target(game, team, g, wm, ctl);
  return fallen ? BodyCommand{} : skills_.walk_to_facing(wm, ctl.target, wm.ball.pos, p_.player.forward_speed);
}

}  // namespace horde::soccer
