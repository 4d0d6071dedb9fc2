// Striker selection: every agent computes its own cost (seconds to reach and play the ball,
// from its own world model) and broadcasts it; each agent then takes the teammate with the
// lowest cost it knows as the striker, with a bonus for the current one (hysteresis) and
// ties broken by the lower uniform number.
#pragma once

#include "soccer/field.h"
#include "soccer/params.h"
#include "soccer/world_model.h"

namespace horde::soccer {

// The cost function; holds only constants.
class StrikerCost {
 public:
  // Keeps the weights, the walking speed and the body radius.
  StrikerCost(const StrikerParams& striker, const PlayerParams& player);

  // Seconds the agent believes it needs to play the ball: walk + turn + detour + opponents
  // in the way + a penalty while fallen. `recent_cycles`: opponents seen this recently count.
  double cost(const WorldModel& wm, bool fallen, int cycle, int recent_cycles) const;

 private:
  // Constants.
  StrikerParams p_;
  double speed_;
  double reach_;
};

// The striker among n candidates: the lowest costs[k] - (k == current ? hysteresis : 0)
// over available[k]; ties go to the lower k. Returns -1 if nobody is available.
int select_striker(const double* costs, const bool* available, int n, int current, double hysteresis);

}  // namespace horde::soccer
