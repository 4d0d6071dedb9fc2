// The ball: a rolling disc whose speed decays exponentially and that stops when slow.
#pragma once

#include "soccer/params.h"
#include "soccer/vec2.h"

namespace horde::soccer {

// Ball state in world coordinates.
struct Ball {
  Vec2 pos;  // centre, m
  Vec2 vel;  // m/s
};

// Precomputed constants of the rolling model.
class BallPhysics {
 public:
  // Precomputes the per-cycle decay for the given cycle length.
  BallPhysics(const BallParams& p, double cycle_seconds);

  // One cycle of rolling: move, then v <- v exp(-dt/tau); stop below the stop speed.
  void roll(Ball& ball) const;
  // Initial speed that makes a ball roll `distance` metres before it stops (inverse of roll()).
  double speed_for_distance(double distance) const;
  // Distance a ball kicked at v0 rolls before it stops (sum of the discrete steps).
  double roll_distance(double v0) const;
  // The factor exp(-dt/tau) applied every cycle.
  double decay() const { return decay_; }

 private:
  // Cycle length, decay factor per cycle, stop speed.
  double dt_;
  double decay_;
  double stop_speed_;
};

}  // namespace horde::soccer
