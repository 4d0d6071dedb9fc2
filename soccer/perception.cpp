#include "soccer/perception.h"

#include <cmath>

namespace horde::soccer {

Perception::Perception(const SimParams& p, const BallPhysics& ball_physics)
    : p_(p.perception),
      dt_(p.clock.cycle_seconds),
      vision_period_(p.clock.vision_period_cycles),
      half_cone_cos_(std::cos(deg(p.perception.view_cone_deg) / 2)),
      ball_decay_(ball_physics.decay()),
      ball_stop_speed_(p.ball.stop_speed),
      heading_error_sd_(deg(p.perception.heading_error_sd_deg)),
      raw_angle_noise_(deg(p.perception.raw_angle_noise_deg)),
      innovation_scale_(std::sqrt(1 - p.perception.pose_error_correlation * p.perception.pose_error_correlation)),
      ball_lost_cycles_(static_cast<int>(std::lround(p.perception.ball_shared_after_seconds / p.clock.cycle_seconds))),
      max_ball_speed_(ball_physics.speed_for_distance(p.skills.kick_max_distance * 1.5)) {}

bool Perception::is_vision_cycle(int cycle) const {
  return p_.mode == PerceptionMode::kFullState || cycle % vision_period_ == 0;
}

void Perception::predict(const GameState& state, int g, WorldModel& wm) const {
  const Side side = side_of(g);
  const PlayerBody& body = state.bodies[g];
  wm.self_pos = to_team_frame(side, body.pos) + wm.pose_error;
  wm.self_heading = wrap_angle(heading_to_team_frame(side, body.heading) + wm.heading_error);
  BallBelief& b = wm.ball;
  if (b.vel.x != 0 || b.vel.y != 0) {
    b.pos += b.vel * dt_;
    b.vel *= ball_decay_;
    if (norm2(b.vel) < ball_stop_speed_ * ball_stop_speed_) b.vel = {};
  }
}

bool Perception::in_cone(Vec2 pos, Vec2 gaze, Vec2 target) const {
  const Vec2 rel = target - pos;
  const double along = dot(rel, gaze);
  // along >= cos(half cone) * |rel|, without a square root when the signs decide.
  if (half_cone_cos_ >= 0) return along >= 0 && along * along >= half_cone_cos_ * half_cone_cos_ * norm2(rel);
  return along >= 0 || along * along <= half_cone_cos_ * half_cone_cos_ * norm2(rel);
}

Vec2 Perception::measure(Vec2 self_true, Vec2 target_true, const MeasureFrame& frame, Rng& rng) const {
  if (p_.mode != PerceptionMode::kRealistic) return target_true;
  // The agent measures distance and bearing in its body frame (tiny noise) and places the
  // object using its own, slightly wrong, pose: pose errors shift everything it sees. The
  // bearing noise is a small rotation (cos d = 1 - d^2/2, sin d = d to 1e-11 at these sizes).
  const Vec2 rel = target_true - self_true;
  const double scale = 1 + p_.raw_distance_noise * rng.normal();
  const double d = raw_angle_noise_ * rng.normal();
  const Vec2 noisy = rotated(rel, 1 - d * d / 2, d) * scale;
  return frame.self_pos + rotated(noisy, frame.cos_error, frame.sin_error);
}

void Perception::observe_ball(const GameState& state, Vec2 seen, WorldModel& wm) const {
  BallBelief& b = wm.ball;
  const int gap = state.cycle - b.seen_cycle;
  if (gap > 0 && gap <= 2 * ball_lost_cycles_) {
    // Alpha-beta filter with alpha = 1 (raw noise is tiny): velocity corrected by the innovation.
    const Vec2 innovation = seen - b.pos;
    b.vel += innovation * (p_.ball_velocity_gain / (gap * dt_));
    const double speed2 = norm2(b.vel);
    if (speed2 > max_ball_speed_ * max_ball_speed_) b.vel *= max_ball_speed_ / std::sqrt(speed2);
  } else if (gap > 0) {
    b.vel = {};
  }
  b.pos = seen;
  b.seen_cycle = state.cycle;
}

void Perception::see(const GameState& state, int g, WorldModel& wm, Rng& rng) const {
  const Side side = side_of(g);
  const int self_slot = team_slot(g);
  const PlayerBody& me = state.bodies[g];
  const Vec2 self_true = to_team_frame(side, me.pos);
  const double heading_true = heading_to_team_frame(side, me.heading);
  if (p_.mode == PerceptionMode::kRealistic) {
    // AR(1) self-localisation error, refreshed with every vision update.
    const double rho = p_.pose_error_correlation;
    wm.pose_error = wm.pose_error * rho + Vec2{rng.normal(), rng.normal()} * (p_.pose_error_sd * innovation_scale_);
    wm.heading_error = wm.heading_error * rho + rng.normal() * heading_error_sd_ * innovation_scale_;
    wm.self_pos = self_true + wm.pose_error;
    wm.self_heading = wrap_angle(heading_true + wm.heading_error);
  }
  const bool everything = p_.mode == PerceptionMode::kFullState;
  // Seen offsets are turned by the heading error and placed at the believed position.
  const MeasureFrame frame{wm.self_pos, std::cos(wm.heading_error), std::sin(wm.heading_error)};
  const Vec2 gaze = from_angle(heading_true + wm.head_pan);

  const Vec2 ball_true = to_team_frame(side, state.ball.pos);
  if (everything) {
    wm.ball.pos = ball_true;
    wm.ball.vel = to_team_frame(side, state.ball.vel);
    wm.ball.seen_cycle = state.cycle;
  } else if (in_cone(self_true, gaze, ball_true)) {
    observe_ball(state, measure(self_true, ball_true, frame, rng), wm);
  }

  for (int k = 0; k < state.team_size; ++k) {
    if (k != self_slot) {
      const PlayerBody& mate = state.body(side, k);
      const Vec2 pos = to_team_frame(side, mate.pos);
      if (everything || in_cone(self_true, gaze, pos)) {
        TeammateBelief& t = wm.mates[k];
        t.pos = measure(self_true, pos, frame, rng);
        t.heading = heading_to_team_frame(side, mate.heading);
        t.pos_cycle = state.cycle;
        if (everything) t.fallen = mate.fallen();
      }
    }
    const PlayerBody& opp = state.body(opponent_of(side), k);
    const Vec2 pos = to_team_frame(side, opp.pos);
    if (everything || in_cone(self_true, gaze, pos)) {
      wm.opponents[k].pos = measure(self_true, pos, frame, rng);
      wm.opponents[k].seen_cycle = state.cycle;
    }
  }
}

void Perception::aim_head(int cycle, int g, WorldModel& wm) const {
  const double limit = deg(p_.head_pan_limit_deg);
  const double phase = 2 * kPi * (cycle * dt_ / p_.head_scan_period_seconds) + 0.9 * g;
  if (wm.ball_age_cycles(cycle) > ball_lost_cycles_) {
    wm.head_pan = limit * std::sin(phase);  // ball lost: sweep the whole pan range
    return;
  }
  const double to_ball = wrap_angle(angle_of(wm.ball.pos - wm.self_pos) - wm.self_heading);
  wm.head_pan = clamp(to_ball + deg(p_.head_scan_amplitude_deg) * std::sin(phase), -limit, limit);
}

void Perception::reset(const GameState& state, int g, WorldModel& wm, Rng& rng) const {
  const Side side = side_of(g);
  wm.ball = {};
  wm.ball.pos = to_team_frame(side, state.ball.pos);
  wm.ball.seen_cycle = state.cycle;
  wm.striker = -1;
  for (auto& m : wm.mates) m = TeammateBelief{};
  for (auto& o : wm.opponents) o = OpponentBelief{};
  if (p_.mode == PerceptionMode::kRealistic) {
    wm.pose_error = Vec2{rng.normal(), rng.normal()} * p_.pose_error_sd;
    wm.heading_error = rng.normal() * heading_error_sd_;
  } else {
    wm.pose_error = {};
    wm.heading_error = 0;
  }
  predict(state, g, wm);
}

}  // namespace horde::soccer
