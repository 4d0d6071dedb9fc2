#include "soccer/roles.h"

namespace horde::soccer {
namespace {

constexpr std::array<std::string_view, kRoleCount> kNames = {
    "SK", "FL", "FR", "EX1L", "EX1R", "ST", "EX1M", "WL", "WR", "WM", "BL", "BR", "BM", "GK", "GKSK"};

}  // namespace

std::string_view role_name(Role r) { return kNames[static_cast<int>(r)]; }

bool role_from_name(std::string_view name, Role& out) {
  for (int i = 0; i < kRoleCount; ++i) {
    if (kNames[i] == name) {
      out = static_cast<Role>(i);
      return true;
    }
  }
  return false;
}

int action_of(Role r) {
  for (int a = 0; a < kChoosableRoles; ++a)
    if (kChoosable[a] == r) return a;
  return -1;
}

}  // namespace horde::soccer
