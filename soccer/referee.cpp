#include "soccer/referee.h"

#include <algorithm>
#include <cmath>

namespace horde::soccer {

const char* play_mode_name(PlayMode m) {
  switch (m) {
    case PlayMode::kKickOff: return "KickOff";
    case PlayMode::kPlayOn: return "PlayOn";
    case PlayMode::kKickIn: return "KickIn";
    case PlayMode::kGoalKick: return "GoalKick";
    case PlayMode::kCornerKick: return "CornerKick";
    case PlayMode::kGoalPause: return "Goal";
    case PlayMode::kGameOver: return "GameOver";
  }
  return "?";
}

Referee::Referee(const SimParams& p, const Field& field) : p_(p), field_(field) {}

Vec2 Referee::kickoff_position(int k, int team_size, bool kicking) const {
  // Goalie on its line, the rest spread over the own half [A]; slot 1 takes the kick.
  static constexpr Vec2 kSpots[kMaxTeamSize] = {
      {-14.0, 0}, {-2.6, 0}, {-4, 3}, {-4, -3}, {-7, 0}, {-7, 5}, {-7, -5}, {-10, 2.5}, {-10, -2.5}, {-2.8, 6}, {-2.8, -6}};
  if (team_size == 1) return kicking ? Vec2{-0.35, 0} : Vec2{-2.6, 0};
  if (k == 1 && kicking) return {-(p_.player.radius + p_.ball.radius + 0.08), 0};
  const Vec2 s = kSpots[k];
  return {s.x * field_.half_length / 15.0, s.y * field_.half_width / 10.0};
}

void Referee::start_mode(RefereeState& ref, PlayMode mode, Side taker, int cycle) const {
  ref.mode = mode;
  ref.taker = taker;
  ref.mode_cycle = cycle;
}

void Referee::place_ball(GameState& state, Vec2 world) const {
  state.ball.pos = world;
  state.ball.vel = {};
}

void Referee::kick_off(GameState& state, RefereeState& ref, Side kicking) const {
  for (Side s : {Side::kLeft, Side::kRight}) {
    for (int k = 0; k < state.team_size; ++k) {
      PlayerBody& b = state.body(s, k);
      b.pos = to_world_frame(s, kickoff_position(k, state.team_size, s == kicking));
      b.vel = {};
      b.heading = heading_to_team_frame(s, 0);  // facing the opponent goal
      b.fallen_cycles = 0;
    }
  }
  place_ball(state, {0, 0});
  start_mode(ref, PlayMode::kKickOff, kicking, state.cycle);
  ref.kickoff_taker = -1;
}

void Referee::on_touch(RefereeState& ref, int g, const GameState& state) const {
  if (is_set_piece(ref.mode)) {
    if (ref.mode == PlayMode::kKickOff && side_of(g) == ref.taker) ref.kickoff_taker = g;
    start_mode(ref, PlayMode::kPlayOn, ref.taker, state.cycle);
  } else if (ref.kickoff_taker >= 0 && g != ref.kickoff_taker) {
    ref.kickoff_taker = -1;
  }
  ref.last_touch = g;
}

RefereeEvent Referee::judge(GameState& state, RefereeState& ref) const {
  const int cycle = state.cycle;
  if (ref.mode == PlayMode::kGameOver) return RefereeEvent::kNone;
  if (ref.mode == PlayMode::kGoalPause) {
    if ((cycle - ref.mode_cycle) * p_.clock.cycle_seconds >= p_.referee.goal_pause_seconds) kick_off(state, ref, ref.taker);
    return RefereeEvent::kNone;
  }
  if (is_set_piece(ref.mode) && (cycle - ref.mode_cycle) * p_.clock.cycle_seconds >= p_.referee.drop_ball_seconds) {
    ++ref.drop_balls;  // drop ball: play on from where the ball is
    start_mode(ref, PlayMode::kPlayOn, ref.taker, cycle);
  }
  const Vec2 b = state.ball.pos;
  const double r = p_.ball.radius;
  const Side toucher = ref.last_touch >= 0 ? side_of(ref.last_touch) : ref.taker;
  if (std::fabs(b.x) > field_.half_length + r) {
    const Side attacker = b.x > 0 ? Side::kLeft : Side::kRight;  // the team attacking this goal
    const Side defender = opponent_of(attacker);
    const double end = b.x > 0 ? 1.0 : -1.0;
    if (std::fabs(b.y) < field_.half_goal_width) {
      const bool straight_from_kickoff = ref.kickoff_taker >= 0 && side_of(ref.kickoff_taker) == attacker;
      if (straight_from_kickoff && !p_.referee.kickoff_direct_goal_allowed) {
        ++ref.disallowed_goals;
        place_ball(state, {end * (field_.half_length - p_.field.penalty_depth), 0});
        start_mode(ref, PlayMode::kGoalKick, defender, cycle);
        ref.kickoff_taker = -1;
        return RefereeEvent::kNone;
      }
      ++ref.score[side_index(attacker)];
      state.ball.vel = {};
      start_mode(ref, PlayMode::kGoalPause, defender, cycle);
      ref.kickoff_taker = -1;
      ref.last_touch = -1;
      return attacker == Side::kLeft ? RefereeEvent::kGoalLeft : RefereeEvent::kGoalRight;
    }
    if (toucher == defender) {
      const double side = b.y > 0 ? 1.0 : -1.0;
      place_ball(state, {end * (field_.half_length - r), side * (field_.half_width - r)});
      start_mode(ref, PlayMode::kCornerKick, attacker, cycle);
    } else {
      place_ball(state, {end * (field_.half_length - p_.field.penalty_depth), 0});
      start_mode(ref, PlayMode::kGoalKick, defender, cycle);
    }
    ref.kickoff_taker = -1;
    return RefereeEvent::kNone;
  }
  if (std::fabs(b.y) > field_.half_width + r) {
    const double side = b.y > 0 ? 1.0 : -1.0;
    const double x = clamp(b.x, -field_.half_length + 0.5, field_.half_length - 0.5);
    place_ball(state, {x, side * (field_.half_width - r)});
    start_mode(ref, PlayMode::kKickIn, opponent_of(toucher), cycle);
    ref.kickoff_taker = -1;
  }
  return RefereeEvent::kNone;
}

void Referee::crowding(GameState& state, RefereeState& ref, Side team) const {
  const Vec2 ball = state.ball.pos;
  const double r_opp = p_.referee.crowding_opponent_radius;
  bool opponent_near = false;
  for (int k = 0; k < state.team_size && !opponent_near; ++k)
    opponent_near = norm2(state.body(opponent_of(team), k).pos - ball) < r_opp * r_opp;
  if (!opponent_near) return;
  // The three non-goalies closest to the ball (insertion into a fixed array: no allocation).
  int order[3] = {-1, -1, -1};
  double d2s[3] = {1e300, 1e300, 1e300};
  for (int k = 0; k < state.team_size; ++k) {
    const int g = player_index(team, k);
    if (is_goalie(g, state)) continue;
    double d2 = norm2(state.bodies[g].pos - ball);
    int g_in = g;
    for (int i = 0; i < 3; ++i) {
      if (d2 < d2s[i]) {
        std::swap(d2, d2s[i]);
        std::swap(g_in, order[i]);
      }
    }
  }
  const double limits[3] = {0, p_.referee.crowding_second_radius, p_.referee.crowding_third_radius};
  for (int i = 1; i < 3; ++i) {
    if (order[i] < 0 || d2s[i] >= limits[i] * limits[i]) continue;
    PlayerBody& b = state.bodies[order[i]];
    b.pos.y = (b.pos.y >= 0 ? 1.0 : -1.0) * field_.half_width;
    b.vel = {};
    ++ref.crowding_removals;
  }
}

void Referee::enforce(GameState& state, RefereeState& ref) const {
  if (ref.mode == PlayMode::kPlayOn) {
    crowding(state, ref, Side::kLeft);
    crowding(state, ref, Side::kRight);
    return;
  }
  if (!is_set_piece(ref.mode)) return;
  const Side defending = opponent_of(ref.taker);
  const double keep = ref.mode == PlayMode::kKickOff ? p_.field.centre_circle_radius + p_.player.radius
                                                     : p_.referee.free_kick_distance;
  for (int k = 0; k < state.team_size; ++k) {
    PlayerBody& b = state.body(defending, k);
    if (ref.mode == PlayMode::kKickOff) {
      Vec2 t = to_team_frame(defending, b.pos);
      t.x = std::min(t.x, -p_.player.radius);
      b.pos = to_world_frame(defending, t);
    }
    const Vec2 d = b.pos - state.ball.pos;
    const double n2 = norm2(d);
    if (n2 < keep * keep) b.pos = state.ball.pos + (n2 > 1e-12 ? d * (keep / std::sqrt(n2)) : Vec2{0, keep});
  }
}

}  // namespace horde::soccer
