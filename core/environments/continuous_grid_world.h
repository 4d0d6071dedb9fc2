// A continuous grid world for Off-PAC, in the style of Degris, White & Sutton (2012): the agent
// is a point in the unit square; each of four actions moves it a fixed step (0.05) north, east,
// south or west, plus Gaussian noise (sd 0.01) on both coordinates; the walls clamp the position
// to [0, 1]. The goal is the square region x >= 1 - goal_size, y >= 1 - goal_size (top-right
// corner); reaching it ends the episode. Reward -1 on every step, the goal step included, so the
// return counts the steps to the goal and a policy that reaches it sooner is strictly better;
// discount 1 until the goal, 0 there (a learner's gamma, 0.99 for Off-PAC, is the question's).
// Start: a fixed point, by default (0.1, 0.1) in the opposite corner.
//
// Observation: "x" and "y".
#pragma once

#include <cstddef>

#include "core/environments/environment.h"

namespace horde {

struct ContinuousGridWorldOptions {
  double move = 0.05;        // length of one move
  double noise_sd = 0.01;    // sd of the Gaussian noise added to each coordinate per step (0: none)
  double goal_size = 0.1;    // side of the goal square in the top-right corner
  double start_x = 0.1;      // start position
  double start_y = 0.1;
  std::size_t step_limit = 0;  // 0: no limit
};

class ContinuousGridWorld : public Environment {
 public:
  static constexpr Index kNorth = 0;  // action: y += move
  static constexpr Index kEast = 1;   // action: x += move
  static constexpr Index kSouth = 2;  // action: y -= move
  static constexpr Index kWest = 3;   // action: x -= move

  explicit ContinuousGridWorld(const ContinuousGridWorldOptions& options = {});
  bool checkpointable() const noexcept override { return true; }  // save() and load() work

  double x() const noexcept { return x_; }  // current position
  double y() const noexcept { return y_; }
  bool in_goal(double x, double y) const noexcept;  // (x, y) lies in the goal region
  const ContinuousGridWorldOptions& options() const noexcept { return options_; }

 private:
  void begin_episode(Rng& rng) override;
  Outcome transition(Index action, Rng& rng) override;
  void save_state(StateWriter& out) const override;  // the position (see Environment::save)
  void load_state(StateReader& in) override;
  void write_observation() noexcept;

  ContinuousGridWorldOptions options_;
  double x_ = 0;
  double y_ = 0;
};

}  // namespace horde
