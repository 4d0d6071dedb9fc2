#include "core/environments/continuous_grid_world.h"

#include <algorithm>

#include "core/check.h"

namespace horde {

ContinuousGridWorld::ContinuousGridWorld(const ContinuousGridWorldOptions& options)
    : Environment("continuous_grid_world", SignalTable({"x", "y"}), 4, options.step_limit), options_(options) {
  constexpr const char* where = "ContinuousGridWorld";
  require_in_range(where, "move", options.move, 1e-9, 1);
  require_non_negative(where, "noise_sd", options.noise_sd);
  require_in_range(where, "goal_size", options.goal_size, 1e-9, 1);
  require_in_range(where, "start_x", options.start_x, 0, 1);
  require_in_range(where, "start_y", options.start_y, 0, 1);
  if (in_goal(options.start_x, options.start_y))
    throw InvalidParameter("ContinuousGridWorld: the start (" + std::to_string(options.start_x) + ", " +
                           std::to_string(options.start_y) + ") lies in the goal region: expected a start outside it");
}

bool ContinuousGridWorld::in_goal(double x, double y) const noexcept {
  return x >= 1 - options_.goal_size && y >= 1 - options_.goal_size;
}

void ContinuousGridWorld::begin_episode(Rng& /*rng: the start is fixed*/) {
  x_ = options_.start_x;
  y_ = options_.start_y;
  write_observation();
}

Environment::Outcome ContinuousGridWorld::transition(Index action, Rng& rng) {
  double dx = 0, dy = 0;
  switch (action) {
    case kNorth: dy = options_.move; break;
    case kEast: dx = options_.move; break;
    case kSouth: dy = -options_.move; break;
    default: dx = -options_.move; break;  // kWest; the base class rejected anything else
  }
  // Both draws on every step, even with sd 0, so the stream does not depend on the options.
  const double noise_x = rng.normal(), noise_y = rng.normal();
  x_ = std::clamp(x_ + dx + options_.noise_sd * noise_x, 0.0, 1.0);
  y_ = std::clamp(y_ + dy + options_.noise_sd * noise_y, 0.0, 1.0);
  write_observation();
  const bool goal = in_goal(x_, y_);
  return {-1.0, goal ? 0.0 : 1.0, goal};
}

void ContinuousGridWorld::write_observation() noexcept {
  observation()[0] = x_;
  observation()[1] = y_;
}

}  // namespace horde
