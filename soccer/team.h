// Teams: a playing style, a role strategy and the tactics of their striker. Presets by name:
// our baselines (hand_tuned, static, scram, learner) and the scripted opponents (swarm,
// dribbler, marker, scram_team), calibrated in soccer/README.md.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "soccer/limits.h"
#include "soccer/vec2.h"

namespace horde::soccer {

// How the supporters (everyone but the striker and the goalie) play.
enum class TeamStyle {
  kFormation,  // the 13-role formation, roles from a RoleStrategy
  kSwarm,      // everybody chases the ball
  kDribbler,   // fixed offsets around the ball; greedy striker
  kMarker,     // priority roles: cover the goal, then mark the most dangerous opponents
};

// How the striker plays the ball.
struct StrikerTactics {
  double shoot_range = 6.0;         // kick at the goal from this close (m)
  double shoot_extra = 2.0;         // shots are aimed this far past the goal line
  double clear_distance = 6.0;      // kick this far when pressed or clearing
  double pressure_radius = 1.0;     // an opponent this close to the ball means "pressed"
  bool kick_when_pressed = true;    // pressed -> kick forward instead of dribbling
  double set_piece_distance = 6.0;  // kick distance at own set pieces
  bool greedy = false;              // striker = nearest to the ball, no cost, no hysteresis
  double aim_spread = 0.35;         // fraction of the goal half-width used to aim away from the goalie
};

// A team: name, style, roles, tactics.
struct TeamSpec {
  std::string name;                       // preset name
  // How the supporters play.
  TeamStyle style = TeamStyle::kFormation;
  std::string role_strategy = "hand_tuned";  // kFormation: hand_tuned, static, scram or external
  StrikerTactics tactics;                 // striker play
  double hysteresis_scale = 1.0;          // multiplies striker.hysteresis_seconds
  double mark_distance = 1.0;             // kMarker: stand this far goal-side of a marked opponent
  std::array<Vec2, kMaxTeamSize> offsets{};  // kDribbler: supporter k's offset from the ball (team frame)
};

// The preset called `name`; throws std::invalid_argument listing the known names.
TeamSpec team_preset(std::string_view name);
// Names of every preset, baselines first.
std::vector<std::string> team_preset_names();

}  // namespace horde::soccer
