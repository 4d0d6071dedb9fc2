// Skills: walk_to (from the agent's beliefs to a body command), dribble and kick (acting on
// the true ball with noise). Planning uses the world model; execution uses the true bodies,
// so a wrong belief makes a skill fail as it would on the server.
#pragma once

#include "core/rng.h"
#include "soccer/ball.h"
#include "soccer/params.h"
#include "soccer/player.h"
#include "soccer/world_model.h"

namespace horde::soccer {

// Skill planning and execution; holds only constants.
class Skills {
 public:
  // Precomputes cone cosines and the contact distance.
  Skills(const SimParams& p, const BallPhysics& ball_physics);

  // Walk towards `target` (team frame) at up to `max_speed`; once near, turn to heading `face`.
  BodyCommand walk_to(const WorldModel& wm, Vec2 target, double face, double max_speed) const;
  // Same, turning to look at team-frame point `look_at` once near (the angle is only computed then).
  BodyCommand walk_to_facing(const WorldModel& wm, Vec2 target, Vec2 look_at, double max_speed) const;
  // Get behind the believed ball to play it towards team-frame direction `dir` (goes round it if needed).
  BodyCommand approach_ball(const WorldModel& wm, double dir, double max_speed) const;
  // Walk the ball forward towards `dir` while it is at the feet (dribble), else approach it.
  BodyCommand dribble(const WorldModel& wm, double dir) const;
  // True if the believed ball is close and in front, and the body faces `dir`: a kick may start.
  bool ready_to_kick(const WorldModel& wm, double dir) const;
  // True if the believed ball is at the feet and in front for a dribble push.
  bool ball_at_feet(const WorldModel& wm) const;

  // Executes a kick of the true ball towards body-relative angle `relative_dir`, `distance`
  // metres (clipped to the kick range), with distance and angle noise. False if out of reach.
  bool kick(const PlayerBody& body, Ball& ball, double relative_dir, double distance, Rng& rng) const;
  // Pushes the true ball ahead if it is inside the dribble cone (direction noise). False otherwise.
  bool dribble_push(const PlayerBody& body, Ball& ball, Rng& rng) const;

 private:
  // Constants.
  SkillParams s_;
  PlayerParams body_;
  BallPhysics ball_physics_;
  double contact_;       // body radius + ball radius
  double kick_cone_cos_;
  double dribble_cone_cos_;
};

}  // namespace horde::soccer
