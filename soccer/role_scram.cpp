// SCRAM baseline over the priority roles' targets.
#include "soccer/role_strategy.h"

namespace horde::soccer {

Role ScramRoles::choose(const RoleContext& ctx) {
  int slots[kMaxTeamSize];
  const int m = supporter_slots(ctx, slots);
  Vec2 agents[kMaxTeamSize];
  Vec2 positions[kChoosableRoles];
  for (int i = 0; i < m; ++i) {
    agents[i] = ctx.positions[slots[i]];
    positions[i] = (*ctx.targets)[static_cast<int>(kRolePriority[i])];
  }
  int position_of[kMaxTeamSize];
  solver_.solve(agents, m, positions, m, position_of);
  for (int i = 0; i < m; ++i)
    if (slots[i] == ctx.self) return kRolePriority[position_of[i]];
  return kRolePriority[0];
}

}  // namespace horde::soccer
