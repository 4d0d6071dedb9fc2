// The decision state an agent keeps from one cycle to the next (besides its world model).
#pragma once

#include "soccer/roles.h"
#include "soccer/vec2.h"

namespace horde::soccer {

// One agent's current role, skill progress and what it asked of its body this cycle.
struct AgentControl {
  Role role = Role::kST;        // role this cycle (SK while striker, GK/GKSK for the goalie)
  Role field_role = Role::kST;  // the last non-striker role decided
  int mark_index = 0;           // marking teams: which priority target the agent covers
  bool was_striker = false;     // striker last cycle (losing it triggers a role decision)
  int kick_cycles_left = 0;     // > 0 while standing to align a kick
  double kick_dir = 0;          // team-frame direction of the kick being aligned
  double kick_distance = 0;     // wanted roll distance of that kick
  bool kick_now = false;        // execute the aligned kick this cycle
  bool dribbling = false;       // push the ball if it is at the feet this cycle
  Vec2 target;                  // where the agent is heading (team frame), for logs and pictures
  double own_cost = 0;          // its striker cost this cycle (what it says)
};

}  // namespace horde::soccer
