// Compile-time capacities: every per-player array is sized by these, so a game never allocates.
#pragma once

namespace horde::soccer {

inline constexpr int kMaxTeamSize = 11;                 // players per side (1..11)
inline constexpr int kMaxPlayers = 2 * kMaxTeamSize;    // both sides
inline constexpr int kNever = -1000000;                 // "cycle" of something never observed

}  // namespace horde::soccer
