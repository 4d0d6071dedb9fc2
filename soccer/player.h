// A NAO-like player body: a disc that walks slowly with a first-order velocity response,
// turns at a bounded rate, walks fastest straight ahead, and can fall and get up.
#pragma once

#include "soccer/params.h"
#include "soccer/vec2.h"

namespace horde::soccer {

// What the body is asked to do this cycle, in the body frame (x forward, y left).
struct BodyCommand {
  Vec2 velocity;       // desired walking velocity, body frame, m/s (limited by the gait)
  double turn = 0;     // desired heading change this cycle, rad (limited by the turn rate)
};

// Physical state of one player (world frame).
struct PlayerBody {
  Vec2 pos;             // centre, m
  Vec2 vel;             // m/s
  double heading = 0;   // rad, world frame
  int fallen_cycles = 0;  // > 0 while lying on the ground: cycles left until standing again
  // True while lying on the ground.
  bool fallen() const { return fallen_cycles > 0; }
};

// The gait: speed limits and the velocity response.
class Gait {
 public:
  // Precomputes the response factor and the turn limit per cycle.
  Gait(const PlayerParams& p, double cycle_seconds);

  // Fastest speed towards body-frame direction `angle` (rad from straight ahead).
  double max_speed(double angle) const;
  // The command's velocity scaled down to what the gait allows in its direction.
  Vec2 limit(Vec2 body_velocity) const;
  // One cycle of motion: turn, first-order velocity response, move. Fallen bodies stop.
  void step(PlayerBody& body, const BodyCommand& command) const;
  // Largest heading change per cycle.
  double max_turn_per_cycle() const { return max_turn_; }

 private:
  // Constants.
  PlayerParams p_;
  double dt_;
  double response_;   // 1 - exp(-dt / tau)
  double max_turn_;
  double full_speed_angle_;
  double cos_full_speed_angle_;
};

}  // namespace horde::soccer
