// Static baseline: the role follows the uniform number only.
#include "soccer/role_strategy.h"

namespace horde::soccer {

Role StaticRoles::choose(const RoleContext& ctx) {
  const int field_index = ctx.self - (ctx.has_goalie ? 1 : 0);
  return kRolePriority[(field_index < 0 ? 0 : field_index) % kChoosableRoles];
}

}  // namespace horde::soccer
