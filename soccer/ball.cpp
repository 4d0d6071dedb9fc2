#include "soccer/ball.h"

#include <cmath>

namespace horde::soccer {

BallPhysics::BallPhysics(const BallParams& p, double cycle_seconds)
    : dt_(cycle_seconds), decay_(std::exp(-cycle_seconds / p.roll_tau)), stop_speed_(p.stop_speed) {}

void BallPhysics::roll(Ball& ball) const {
  if (ball.vel.x == 0 && ball.vel.y == 0) return;
  ball.pos += ball.vel * dt_;
  ball.vel *= decay_;
  if (norm2(ball.vel) < stop_speed_ * stop_speed_) ball.vel = {};
}

double BallPhysics::roll_distance(double v0) const {
  // Steps with speed v0 q^k, k = 0..K-1, where K is the first k with v0 q^k < stop speed.
  if (v0 < stop_speed_ || v0 <= 0) return v0 > 0 ? v0 * dt_ : 0;
  const double steps = std::floor(std::log(stop_speed_ / v0) / std::log(decay_)) + 1;
  return v0 * dt_ * (1 - std::pow(decay_, steps)) / (1 - decay_);
}

double BallPhysics::speed_for_distance(double distance) const {
  if (distance <= 0) return 0;
  // Without the stop: d = v0 dt / (1 - q); the stop removes about stop_speed dt / (1 - q).
  const double per_speed = dt_ / (1 - decay_);
  return distance / per_speed + stop_speed_;
}

}  // namespace horde::soccer
