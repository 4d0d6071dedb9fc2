// Recording a game: one frame every N cycles (positions, headings, roles, targets, ball,
// play mode, score), written as compact JSON that the SVG and HTML renderers read.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "soccer/limits.h"
#include "soccer/referee.h"
#include "soccer/roles.h"

namespace horde::soccer {

// The game being recorded (game.h).
class Game;

// One player in a frame (world frame).
struct LoggedPlayer {
  float x = 0, y = 0;      // position
  float heading = 0;       // rad
  Role role = Role::kST;   // role it holds
  bool fallen = false;     // lying down
  float target_x = 0, target_y = 0;  // where it is heading
};

// The game at one cycle.
struct LoggedFrame {
  int cycle = 0;                               // game cycle
  PlayMode mode = PlayMode::kKickOff;          // play mode
  std::array<int, 2> score{};                  // goals by side
  float ball_x = 0, ball_y = 0;                // ball centre
  std::array<LoggedPlayer, kMaxPlayers> players{};  // by global index (unused slots zero)
};

// What does not change during a game.
struct LogMeta {
  std::string left_team, right_team;  // preset names
  int team_size = 0;                  // players per side
  double length = 30, width = 20, goal_width = 2.1;       // field
  double penalty_depth = 1.8, penalty_width = 6, centre_circle = 2;
  double player_radius = 0.2, ball_radius = 0.042;
  double cycle_seconds = 0.02;        // for the replay clock
};

// A recorded game.
class GameLog {
 public:
  // Called by the Game at construction: copies the meta data and the first frame.
  void begin(const Game& game);
  // Called by the Game every log_every cycles.
  void record(const Game& game);
  // The recorded frames in order.
  const std::vector<LoggedFrame>& frames() const { return frames_; }
  // The meta data.
  const LogMeta& meta() const { return meta_; }
  // The whole log as JSON: {"meta": {...}, "frames": [[cycle, mode, l, r, bx, by, [[x, y, h, role, fallen, tx, ty], ...]], ...]}.
  std::string to_json() const;
  // Writes to_json() to a file; throws std::runtime_error if it cannot.
  void write_json(const std::string& path) const;

 private:
  // What was recorded.
  LogMeta meta_;
  std::vector<LoggedFrame> frames_;
};

// The frame of a running game (as record() stores it).
LoggedFrame capture_frame(const Game& game);

}  // namespace horde::soccer
