// The role-assignment reward of the paper (section 5): per decision interval, the change of
// the ball's x (towards the opponent goal), -0.01 per cycle, -5 if a teammate stands within
// 1.5 m at the end of the interval; goals end the episode with z = +100 / -100.
#pragma once

#include "soccer/params.h"

namespace horde::soccer {

// The reward pieces of one decision interval.
struct RewardPieces {
  double ball_dx = 0;       // ball x at the end minus at the start (team frame)
  int cycles = 0;           // cycles in the interval
  bool crowded = false;     // a teammate within crowd_radius at the end
  // r = ball_dx - cycle_penalty * cycles - (crowded ? crowd_penalty : 0).
  double reward(const RewardParams& p) const { return ball_dx - p.cycle_penalty * cycles - (crowded ? p.crowd_penalty : 0); }
};

// z of a goal from a team's view: +goal_reward if it scored, -goal_reward if it conceded.
inline double goal_outcome(const RewardParams& p, bool scored) { return scored ? p.goal_reward : -p.goal_reward; }

}  // namespace horde::soccer
