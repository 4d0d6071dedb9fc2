#include "soccer/role_strategy.h"

#include <stdexcept>
#include <string>

namespace horde::soccer {

int supporter_slots(const RoleContext& ctx, int* slots) {
  int n = 0;
  for (int k = ctx.has_goalie ? 1 : 0; k < ctx.team_size; ++k)
    if (k != ctx.striker) slots[n++] = k;
  return n;
}

ExternalRoles::ExternalRoles() { roles_.fill(Role::kST); }

Role ExternalRoles::choose(const RoleContext& ctx) {
  if (set_[ctx.self]) return roles_[ctx.self];
  return fallback_.choose(ctx);
}

void ExternalRoles::set_role(int slot, Role role) {
  if (slot < 0 || slot >= kMaxTeamSize || action_of(role) < 0)
    throw std::invalid_argument("ExternalRoles::set_role: slot " + std::to_string(slot) + " role " +
                                std::string(role_name(role)) + ": expected a slot in [0, 10] and a choosable role");
  roles_[slot] = role;
  set_[slot] = true;
}

void ExternalRoles::clear() { set_.fill(false); }

std::unique_ptr<RoleStrategy> make_role_strategy(std::string_view name) {
  if (name == "hand_tuned") return std::make_unique<HandTunedRoles>();
  if (name == "static") return std::make_unique<StaticRoles>();
  if (name == "scram") return std::make_unique<ScramRoles>();
  if (name == "external") return std::make_unique<ExternalRoles>();
  throw std::invalid_argument("unknown role strategy '" + std::string(name) +
                              "': expected hand_tuned, static, scram or external");
}

}  // namespace horde::soccer
