// The paper's hand-tuned assignment: fixed role priorities, nearest free agent takes the next role.
#include <limits>

#include "soccer/role_strategy.h"

namespace horde::soccer {

Role HandTunedRoles::choose(const RoleContext& ctx) {
  int slots[kMaxTeamSize];
  const int m = supporter_slots(ctx, slots);
  bool taken[kMaxTeamSize] = {};
  for (int r = 0; r < m && r < kChoosableRoles; ++r) {
    const Role role = kRolePriority[r];
    const Vec2 target = (*ctx.targets)[static_cast<int>(role)];
    int nearest = -1;
    double nearest_d2 = std::numeric_limits<double>::infinity();
    for (int i = 0; i < m; ++i) {
      if (taken[i]) continue;
      const double d2 = norm2(ctx.positions[slots[i]] - target);
      if (d2 < nearest_d2) {  // strict: ties go to the lower uniform number
        nearest_d2 = d2;
        nearest = i;
      }
    }
    taken[nearest] = true;
    if (slots[nearest] == ctx.self) return role;
  }
  // The agent believes itself striker or is not counted (e.g. it thinks it is the goalie).
  return kRolePriority[0];
}

}  // namespace horde::soccer
