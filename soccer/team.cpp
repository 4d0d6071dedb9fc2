#include "soccer/team.h"

#include <stdexcept>

namespace horde::soccer {

std::vector<std::string> team_preset_names() {
  return {"hand_tuned", "static", "scram", "learner", "swarm", "dribbler", "marker", "scram_team"};
}

TeamSpec team_preset(std::string_view name) {
  TeamSpec t;
  t.name = std::string(name);
  if (name == "hand_tuned" || name == "static" || name == "scram") {
    t.role_strategy = std::string(name);
    return t;
  }
  if (name == "learner") {
    t.role_strategy = "external";
    return t;
  }
  if (name == "swarm") {
    // Everybody runs at the ball and kicks it forward at once.
    t.style = TeamStyle::kSwarm;
    t.tactics.shoot_range = 7.0;
    t.tactics.pressure_radius = 1.5;
    t.tactics.greedy = true;
    return t;
  }
  if (name == "dribbler") {
    // A greedy striker that dribbles almost to the goal; supporters at fixed offsets.
    t.style = TeamStyle::kDribbler;
    t.tactics.shoot_range = 4.0;
    t.tactics.kick_when_pressed = false;
    t.tactics.greedy = true;
    t.offsets = {Vec2{-3, 2.5}, Vec2{-3, -2.5}, Vec2{-7, 0}, Vec2{-1, 5}, Vec2{-1, -5},
                 Vec2{-10, 3},  Vec2{-10, -3},  Vec2{-5, 6}, Vec2{-5, -6}, Vec2{-12, 0}, Vec2{2, 0}};
    return t;
  }
  if (name == "marker") {
    // Goal-side marking by priority, long kicks.
    t.style = TeamStyle::kMarker;
    t.tactics.shoot_range = 8.0;
    t.tactics.clear_distance = 8.0;
    t.tactics.set_piece_distance = 8.0;
    t.tactics.pressure_radius = 1.2;
    return t;
  }
  if (name == "scram_team") {
    // The formation with SCRAM roles and a keener striker.
    t.role_strategy = "scram";
    t.tactics.shoot_range = 7.0;
    t.tactics.pressure_radius = 1.2;
    return t;
  }
  std::string known;
  for (const auto& n : team_preset_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown team '" + std::string(name) + "': expected one of " + known);
}

}  // namespace horde::soccer
