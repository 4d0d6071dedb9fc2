// The physical state of a game: bodies and ball in world coordinates, plus the indexing of
// players. Player g = side * kMaxTeamSize + k, where k = uniform number - 1.
#pragma once

#include <array>

#include "soccer/ball.h"
#include "soccer/field.h"
#include "soccer/limits.h"
#include "soccer/player.h"

namespace horde::soccer {

// Global player index of the k-th player (0-based) of a side.
inline constexpr int player_index(Side s, int k) { return side_index(s) * kMaxTeamSize + k; }
// Side of global player g.
inline constexpr Side side_of(int g) { return g < kMaxTeamSize ? Side::kLeft : Side::kRight; }
// Index within its team (uniform number - 1) of global player g.
inline constexpr int team_slot(int g) { return g % kMaxTeamSize; }

// Bodies and ball (world frame) and the clock.
struct GameState {
  std::array<PlayerBody, kMaxPlayers> bodies{};  // slots k >= team_size are unused
  Ball ball;                                      // the ball
  int team_size = 0;                              // players per side
  int cycle = 0;                                  // cycles since the start of the game

  // The body of player k of side s.
  PlayerBody& body(Side s, int k) { return bodies[player_index(s, k)]; }
  // The body of player k of side s.
  const PlayerBody& body(Side s, int k) const { return bodies[player_index(s, k)]; }
};

}  // namespace horde::soccer
