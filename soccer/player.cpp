#include "soccer/player.h"

#include <cmath>

namespace horde::soccer {

Gait::Gait(const PlayerParams& p, double cycle_seconds)
    : p_(p),
      dt_(cycle_seconds),
      response_(1 - std::exp(-cycle_seconds / p.velocity_tau)),
      max_turn_(p.turn_rate * cycle_seconds),
      full_speed_angle_(deg(p.full_speed_angle_deg)),
      cos_full_speed_angle_(std::cos(full_speed_angle_)) {}

double Gait::max_speed(double angle) const {
  const double a = std::fabs(angle);
  if (a <= full_speed_angle_) return p_.forward_speed;
  const double right_angle = kPi / 2;
  if (a <= right_angle) {
    // Linear from full forward speed at the full-speed angle to the sideways speed at 90 degrees.
    const double t = (a - full_speed_angle_) / (right_angle - full_speed_angle_);
    return p_.forward_speed + t * (p_.side_speed - p_.forward_speed);
  }
  const double t = (a - right_angle) / right_angle;  // 90 -> 180 degrees: sideways -> backwards
  return p_.side_speed + t * (p_.back_speed - p_.side_speed);
}

Vec2 Gait::limit(Vec2 v) const {
  const double speed2 = norm2(v);
  if (speed2 == 0) return v;
  const double speed = std::sqrt(speed2);
  // Inside the full-speed cone no angle is needed (the common case when walking to a target).
  const double cap = v.x >= cos_full_speed_angle_ * speed ? p_.forward_speed : max_speed(std::atan2(v.y, v.x));
  return speed > cap ? v * (cap / speed) : v;
}

void Gait::step(PlayerBody& body, const BodyCommand& command) const {
  if (body.fallen()) {
    body.vel = {};
    --body.fallen_cycles;
    return;
  }
  body.heading = wrap_angle(body.heading + clamp(command.turn, -max_turn_, max_turn_));
  const Vec2 wanted = rotated(limit(command.velocity), body.heading);
  body.vel += (wanted - body.vel) * response_;
  body.pos += body.vel * dt_;
}

}  // namespace horde::soccer
