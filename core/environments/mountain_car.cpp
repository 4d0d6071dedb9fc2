#include "core/environments/mountain_car.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/check.h"

namespace horde {

MountainCar::MountainCar(const MountainCarOptions& options)
    : Environment("mountain_car", SignalTable({"position", "velocity"}), 3, options.step_limit) {}

void MountainCar::set_state(double position, double velocity) {
  if (!started())
    throw std::logic_error("MountainCar.set_state: before reset(seed)");
  require_in_range("MountainCar.set_state", "position", position, kMinPosition, kMaxPosition);
  require_in_range("MountainCar.set_state", "velocity", velocity, -kMaxSpeed, kMaxSpeed);
  position_ = position;
  velocity_ = velocity;
  write_observation();
}

void MountainCar::begin_episode(Rng& rng) {
  position_ = rng.uniform(kStartLow, kStartHigh);
  velocity_ = 0;
  write_observation();
}

Environment::Outcome MountainCar::transition(Index action, Rng& /*rng: the dynamics are deterministic*/) {
  const double throttle = static_cast<double>(action) - 1.0;
  velocity_ = std::clamp(velocity_ + 0.001 * throttle - 0.0025 * std::cos(3.0 * position_), -kMaxSpeed, kMaxSpeed);
  position_ += velocity_;
  if (position_ <= kMinPosition) {  // inelastic wall: the car stops
    position_ = kMinPosition;
    velocity_ = 0;
  }
  const bool goal = position_ >= kMaxPosition;
  if (goal) position_ = kMaxPosition;
  write_observation();
  return {-1.0, goal ? 0.0 : 1.0, goal};
}

void MountainCar::write_observation() noexcept {
  observation()[0] = position_;
  observation()[1] = velocity_;
}

}  // namespace horde
