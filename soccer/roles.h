// The 13 roles of the primary formation plus the goalie's two, and the 12 that a learning
// agent may choose (paper section 4).
#pragma once

#include <array>
#include <string_view>

namespace horde::soccer {

// A role: a behaviour and (except SK/GKSK) a target position.
enum class Role : unsigned char {
  kSK,    // striker: the only active role
  kFL,    // forward left   b + (0, 2)
  kFR,    // forward right  b - (0, 2)
  kEX1L,  // extended forward left  b + (0, 4)
  kEX1R,  // extended forward right b - (0, 4)
  kST,    // stopper (x_b - 2, y_b)
  kEX1M,  // extended middle: blocks the opponent closest to the agent
  kWL,    // wing left
  kWR,    // wing right
  kWM,    // wing middle
  kBL,    // back left
  kBR,    // back right
  kBM,    // back middle
  kGK,    // goal keeper
  kGKSK,  // goal keeper acting as striker (ball within its reach)
};

inline constexpr int kRoleCount = 15;        // all roles
inline constexpr int kChoosableRoles = 12;   // the RL action set: every role but SK, GK, GKSK

// The 12 choosable roles in action order (action a <-> kChoosable[a]).
inline constexpr std::array<Role, kChoosableRoles> kChoosable = {
    Role::kFL, Role::kFR, Role::kEX1L, Role::kEX1R, Role::kST, Role::kEX1M,
    Role::kWL, Role::kWR, Role::kWM,   Role::kBL,   Role::kBR, Role::kBM};

// Short name ("SK", "EX1L", ...).
std::string_view role_name(Role r);
// Role for a short name; returns false if unknown.
bool role_from_name(std::string_view name, Role& out);
// Action index 0..11 of a choosable role, or -1.
int action_of(Role r);

}  // namespace horde::soccer
