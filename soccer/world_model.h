// What one agent believes about the game, in its team frame (it attacks +x): its own pose
// (with self-localisation error), the ball (last seen + constant-velocity prediction),
// teammates (from vision and messages) and opponents (from vision).
#pragma once

#include <array>

#include "soccer/limits.h"
#include "soccer/vec2.h"

namespace horde::soccer {

// The believed ball.
struct BallBelief {
  Vec2 pos;                 // predicted centre now
  Vec2 vel;                 // estimated velocity
  int seen_cycle = kNever;  // last cycle it was seen (or heard of, when shared)
};

// A believed teammate: position from vision or its own messages, plus what it said.
struct TeammateBelief {
  Vec2 pos;                          // last known position
  double heading = 0;                // last known heading
  int pos_cycle = kNever;            // when pos was observed
  bool fallen = false;               // from its last message
  double striker_cost = 1e9;         // its own cost, from its last message
  int heard_cycle = kNever;          // when its last message arrived
  Vec2 ball;                         // where it saw the ball (from its last message)
  int ball_cycle = kNever;           // when it saw the ball
};

// A believed opponent (vision only).
struct OpponentBelief {
  Vec2 pos;                // last seen position
  int seen_cycle = kNever; // last cycle seen
};

// The world model of one agent.
struct WorldModel {
  Vec2 self_pos;                 // self-localised position
  double self_heading = 0;       // self-localised heading
  Vec2 pose_error;               // AR(1) localisation error (team frame), added to the true pose
  double heading_error = 0;      // AR(1) heading error
  double head_pan = 0;           // head yaw relative to the body (for the vision cone)
  BallBelief ball;               // the ball
  std::array<TeammateBelief, kMaxTeamSize> mates;      // by uniform number - 1 (own entry unused)
  std::array<OpponentBelief, kMaxTeamSize> opponents;  // by opponent uniform number - 1
  int striker = -1;              // teammate index this agent believes is the striker (-1 none yet)

  // Seconds since the ball was last seen or heard of, at `cycle`.
  int ball_age_cycles(int cycle) const { return cycle - ball.seen_cycle; }
};

}  // namespace horde::soccer
