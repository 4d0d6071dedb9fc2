// The referee of the 2012-2014 server: kick-off (opponents outside the centre circle in
// their own half, no goal straight from the taker), goal -> pause -> the conceding team kicks
// off, kick-in, goal kick, corner, drop ball when a set piece stays untouched, and the
// crowding rule. No offside.
#pragma once

#include <array>

#include "soccer/field.h"
#include "soccer/game_state.h"
#include "soccer/params.h"

namespace horde::soccer {

// The play modes.
enum class PlayMode : unsigned char { kKickOff, kPlayOn, kKickIn, kGoalKick, kCornerKick, kGoalPause, kGameOver };

// Name of a play mode ("KickOff", "PlayOn", ...).
const char* play_mode_name(PlayMode m);
// True for the modes in which one team restarts play (kick-off, kick-in, goal kick, corner).
inline constexpr bool is_set_piece(PlayMode m) {
  return m == PlayMode::kKickOff || m == PlayMode::kKickIn || m == PlayMode::kGoalKick || m == PlayMode::kCornerKick;
}

// What the referee keeps track of.
struct RefereeState {
  PlayMode mode = PlayMode::kKickOff;  // current play mode
  Side taker = Side::kLeft;            // team of the set piece (in kGoalPause: the team that conceded)
  int mode_cycle = 0;                  // cycle at which the mode began
  int last_touch = -1;                 // global index of the last player to touch the ball
  int kickoff_taker = -1;              // the kick-off taker, while nobody else has touched the ball
  std::array<int, 2> score{};          // goals by side
  int disallowed_goals = 0;            // goals scored straight from the kick-off taker
  int crowding_removals = 0;           // players moved to the touchline by the crowding rule
  int drop_balls = 0;                  // set pieces that timed out
};

// An event the referee reports after judging a cycle.
enum class RefereeEvent { kNone, kGoalLeft, kGoalRight };

// Applies the rules; holds only constants.
class Referee {
 public:
  // Keeps the rules' parameters and the field.
  Referee(const SimParams& p, const Field& field);

  // Beams everybody to kick-off positions, ball at the centre, mode kKickOff for `kicking`.
  void kick_off(GameState& state, RefereeState& ref, Side kicking) const;
  // Player g touched the ball this cycle.
  void on_touch(RefereeState& ref, int g, const GameState& state) const;
  // After the physics of a cycle: goals, ball out of play, timers. Places the ball for set pieces.
  RefereeEvent judge(GameState& state, RefereeState& ref) const;
  // Moves players that break the rules of the current mode (set-piece distance, kick-off
  // halves) and applies the crowding rule during play on.
  void enforce(GameState& state, RefereeState& ref) const;
  // True if player g is its team's goalie (uniform 1 when a team has 2 or more players).
  static bool is_goalie(int g, const GameState& state) { return state.team_size >= 2 && team_slot(g) == 0; }
  // Team-frame kick-off position of slot k (the kicking team's first field player stands at the ball).
  Vec2 kickoff_position(int k, int team_size, bool kicking) const;

 private:
  // Helpers of judge() and enforce().
  void start_mode(RefereeState& ref, PlayMode mode, Side taker, int cycle) const;
  void place_ball(GameState& state, Vec2 world) const;
  void crowding(GameState& state, RefereeState& ref, Side team) const;

  // Constants.
  SimParams p_;
  Field field_;
};

}  // namespace horde::soccer
