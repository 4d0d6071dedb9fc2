// Vision and self-localisation: turns the true GameState into one agent's WorldModel.
// Realistic: 120-degree cone around the gaze, tiny raw noise, AR(1) pose error that shifts
// everything seen. Noiseless-cone: the cone only. Full-state: everything, exactly, every cycle.
#pragma once

#include "core/rng.h"
#include "soccer/field.h"
#include "soccer/game_state.h"
#include "soccer/params.h"
#include "soccer/world_model.h"

namespace horde::soccer {

// Updates world models; holds only constants, so one instance serves every agent.
class Perception {
 public:
  // Precomputes the cone, noise and filter constants.
  Perception(const SimParams& p, const BallPhysics& ball_physics);

  // Every cycle, before any decision: self pose from the true pose plus the error, ball prediction.
  void predict(const GameState& state, int g, WorldModel& wm) const;
  // True on the cycles at which agents receive a vision update.
  bool is_vision_cycle(int cycle) const;
  // A vision update for player g: new pose error, objects inside the cone. `rng` is g's own stream.
  void see(const GameState& state, int g, WorldModel& wm, Rng& rng) const;
  // Points the head at the believed ball, sweeping around it (wider when the ball is lost).
  void aim_head(int cycle, int g, WorldModel& wm) const;
  // True if team-frame point `target` is inside the cone of an agent at `pos` looking along unit `gaze`.
  bool in_cone(Vec2 pos, Vec2 gaze, Vec2 target) const;
  // Initialises a world model at kick-off: the agent knows where it and the ball are.
  void reset(const GameState& state, int g, WorldModel& wm, Rng& rng) const;

 private:
  // Where the agent believes a seen object is: its believed position and heading error.
  struct MeasureFrame {
    Vec2 self_pos;
    double cos_error, sin_error;
  };
  // Ball filter update and the noisy placement of one seen object.
  void observe_ball(const GameState& state, Vec2 seen, WorldModel& wm) const;
  Vec2 measure(Vec2 self_true, Vec2 target_true, const MeasureFrame& frame, Rng& rng) const;

  // Constants.
  PerceptionParams p_;
  double dt_;
  int vision_period_;
  double half_cone_cos_;     // cosine of half the opening angle
  double ball_decay_;
  double ball_stop_speed_;
  double heading_error_sd_;
  double raw_angle_noise_;   // rad
  double innovation_scale_;  // sqrt(1 - rho^2): keeps the AR(1) stationary sd fixed
  int ball_lost_cycles_;
  double max_ball_speed_;    // the filter's velocity estimate is capped (no ball is faster)
};

}  // namespace horde::soccer
