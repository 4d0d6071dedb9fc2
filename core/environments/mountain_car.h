// Mountain Car, with the dynamics of Sutton & Barto (2nd ed., example 10.1) exactly:
//   v' = bound_v(v + 0.001 A - 0.0025 cos(3 x)),  x' = bound_x(x + v'),
// A in {-1, 0, +1} (actions 0, 1, 2), x in [-1.2, 0.5], v in [-0.07, 0.07]. Reaching the left
// bound resets v' to 0; reaching the right bound (x' >= 0.5) is the goal and ends the episode.
// Reward -1 on every step, the goal step included; discount 1 until the goal, 0 there.
// Start: x ~ U[-0.6, -0.4), v = 0. An optional step limit cuts long episodes (discount stays 1).
//
// Observation: "position" (x) and "velocity" (v).
#pragma once

#include <cstddef>

#include "core/environments/environment.h"

namespace horde {

struct MountainCarOptions {
  std::size_t step_limit = 0;  // 0: no limit
};

class MountainCar : public Environment {
 public:
  static constexpr double kMinPosition = -1.2;   // left wall
  static constexpr double kMaxPosition = 0.5;    // goal
  static constexpr double kMaxSpeed = 0.07;      // |v| bound
  static constexpr double kStartLow = -0.6;      // start position range [low, high)
  static constexpr double kStartHigh = -0.4;
  static constexpr Index kReverse = 0;           // action: throttle -1
  static constexpr Index kCoast = 1;             // action: throttle 0
  static constexpr Index kForward = 2;           // action: throttle +1

  explicit MountainCar(const MountainCarOptions& options = {});
  bool checkpointable() const noexcept override { return true; }  // save() and load() work

  double position() const noexcept { return position_; }  // x
  double velocity() const noexcept { return velocity_; }  // v
  // Puts the car at (position, velocity) in the current episode (after reset), e.g. to test a
  // chosen state; throws InvalidParameter outside the bounds, std::logic_error before reset.
  void set_state(double position, double velocity);

 private:
  void begin_episode(Rng& rng) override;
  Outcome transition(Index action, Rng& rng) override;
  void save_state(StateWriter& out) const override;  // the position (see Environment::save)
  void load_state(StateReader& in) override;
  void write_observation() noexcept;

  double position_ = 0;
  double velocity_ = 0;
};

}  // namespace horde
