#include "soccer/skills.h"

#include <algorithm>
#include <cmath>

namespace horde::soccer {
namespace {

constexpr double kNearTarget = 0.6;   // closer than this, the agent walks omnidirectionally [A]
constexpr double kDeadband = 0.03;    // closer than this, it stands

// Ball position in the body frame (x ahead) from a world-frame offset and a heading.
Vec2 body_frame(Vec2 offset, double heading) { return rotated(offset, -heading); }

}  // namespace

Skills::Skills(const SimParams& p, const BallPhysics& ball_physics)
    : s_(p.skills),
      body_(p.player),
      ball_physics_(ball_physics),
      contact_(p.player.radius + p.ball.radius),
      kick_cone_cos_(std::cos(deg(p.skills.kick_cone_deg))),
      dribble_cone_cos_(std::cos(deg(p.skills.dribble_cone_deg))) {}

BodyCommand Skills::walk_to(const WorldModel& wm, Vec2 target, double face, double max_speed) const {
  BodyCommand c;
  const Vec2 d = target - wm.self_pos;
  const double dist = norm(d);
  if (dist > kNearTarget) {
    c.turn = wrap_angle(angle_of(d) - wm.self_heading);
    c.velocity = body_frame(d * (max_speed / dist), wm.self_heading);
  } else {
    c.turn = wrap_angle(face - wm.self_heading);
    if (dist > kDeadband) c.velocity = body_frame(d * (max_speed / kNearTarget), wm.self_heading);
  }
  return c;
}

BodyCommand Skills::walk_to_facing(const WorldModel& wm, Vec2 target, Vec2 look_at, double max_speed) const {
  const Vec2 d = target - wm.self_pos;
  if (norm2(d) > kNearTarget * kNearTarget) return walk_to(wm, target, 0, max_speed);  // face unused when far
  return walk_to(wm, target, angle_of(look_at - wm.self_pos), max_speed);
}

BodyCommand Skills::approach_ball(const WorldModel& wm, double dir, double max_speed) const {
  const Vec2 ball = wm.ball.pos;
  const Vec2 along = from_angle(dir);
  const Vec2 behind = ball - along * (contact_ + 0.04);
  const Vec2 rel = wm.self_pos - ball;
  const double ahead = dot(rel, along);
  if (ahead > -0.1 && norm2(rel) < 1.2 * 1.2) {
    // On the wrong side: walk round the ball at a safe distance, on the side the agent is on.
    const Vec2 side = left_normal(along);
    const double sign = dot(rel, side) >= 0 ? 1.0 : -1.0;
    return walk_to(wm, ball - along * 0.45 + side * (0.55 * sign), dir, max_speed);
  }
  return walk_to(wm, behind, dir, max_speed);
}

bool Skills::ball_at_feet(const WorldModel& wm) const {
  const Vec2 rel = body_frame(wm.ball.pos - wm.self_pos, wm.self_heading);
  const double d2 = norm2(rel);
  return d2 <= s_.dribble_reach * s_.dribble_reach && rel.x > 0 && rel.x * rel.x >= dribble_cone_cos_ * dribble_cone_cos_ * d2;
}

BodyCommand Skills::dribble(const WorldModel& wm, double dir) const {
  const Vec2 rel = body_frame(wm.ball.pos - wm.self_pos, wm.self_heading);
  const double misaligned = std::fabs(wrap_angle(dir - wm.self_heading));
  if (norm2(rel) > 0.6 * 0.6 || rel.x < 0 || misaligned > deg(45)) return approach_ball(wm, dir, body_.forward_speed);
  // Ball near the feet and roughly the right way: walk through it, steering it to the centre.
  BodyCommand c;
  c.turn = wrap_angle(dir - wm.self_heading);
  c.velocity = {s_.dribble_max_speed, clamp(rel.y * 2.0, -0.2, 0.2)};
  return c;
}

bool Skills::ready_to_kick(const WorldModel& wm, double dir) const {
  const Vec2 rel = body_frame(wm.ball.pos - wm.self_pos, wm.self_heading);
  const double d2 = norm2(rel);
  const bool in_reach = d2 <= s_.kick_reach * s_.kick_reach && rel.x > 0 &&
                        rel.x * rel.x >= kick_cone_cos_ * kick_cone_cos_ * d2;
  return in_reach && std::fabs(wrap_angle(dir - wm.self_heading)) < deg(20) && norm2(wm.ball.vel) < 0.3 * 0.3;
}

bool Skills::kick(const PlayerBody& body, Ball& ball, double relative_dir, double distance, Rng& rng) const {
  if (body.fallen()) return false;
  const Vec2 rel = body_frame(ball.pos - body.pos, body.heading);
  const double d2 = norm2(rel);
  if (d2 > s_.kick_reach * s_.kick_reach || rel.x <= 0 || rel.x * rel.x < kick_cone_cos_ * kick_cone_cos_ * d2) return false;
  const double wanted = clamp(distance, s_.kick_min_distance, s_.kick_max_distance);
  const double rolled = std::max(0.1, wanted * (1 + s_.kick_distance_noise * rng.normal()));
  const double angle = body.heading + relative_dir + deg(s_.kick_angle_noise_deg) * rng.normal();
  ball.vel = from_angle(angle) * ball_physics_.speed_for_distance(rolled);
  return true;
}

bool Skills::dribble_push(const PlayerBody& body, Ball& ball, Rng& rng) const {
  if (body.fallen()) return false;
  const Vec2 offset = ball.pos - body.pos;
  const Vec2 rel = body_frame(offset, body.heading);
  const double d2 = norm2(rel);
  if (d2 > s_.dribble_reach * s_.dribble_reach || rel.x <= 0 || rel.x * rel.x < dribble_cone_cos_ * dribble_cone_cos_ * d2)
    return false;
  const Vec2 heading = from_angle(body.heading);
  const double walking = std::max(0.0, dot(body.vel, heading));
  const double push = s_.dribble_push_gain * std::max(walking, 0.25);
  if (dot(ball.vel, heading) >= push) return false;  // already rolling ahead
  ball.vel = from_angle(body.heading + deg(s_.dribble_noise_deg) * rng.normal()) * push;
  return true;
}

}  // namespace horde::soccer
