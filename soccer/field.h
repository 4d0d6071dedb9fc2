// Field geometry and the rule tests that depend only on a position: goals, touchlines,
// penalty areas. Coordinates: centre (0, 0), x along the length, the left team's home goal
// at x = -length/2. Team logic works in its own team frame, where it always attacks +x.
#pragma once

#include "soccer/params.h"
#include "soccer/vec2.h"

namespace horde::soccer {

// The two teams. kLeft defends x < 0 and is "our" (home) team in matches.
enum class Side { kLeft = 0, kRight = 1 };

// The other team.
inline constexpr Side opponent_of(Side s) { return s == Side::kLeft ? Side::kRight : Side::kLeft; }
// 0 for kLeft, 1 for kRight (array index).
inline constexpr int side_index(Side s) { return static_cast<int>(s); }

// World position -> the team's own frame (the right team sees the field turned by 180 degrees).
inline constexpr Vec2 to_team_frame(Side s, Vec2 world) { return s == Side::kLeft ? world : -world; }
// Team frame -> world (the same turn is its own inverse).
inline constexpr Vec2 to_world_frame(Side s, Vec2 team) { return to_team_frame(s, team); }
// World heading -> team-frame heading.
inline double heading_to_team_frame(Side s, double heading) {
  return s == Side::kLeft ? heading : wrap_angle(heading + kPi);
}

// Derived field quantities used every cycle.
struct Field {
  // Derives the half sizes from the parameters.
  explicit Field(const FieldParams& p);

  double half_length;      // goal lines at x = +-half_length
  double half_width;       // touchlines at y = +-half_width
  double half_goal_width;  // posts at y = +-half_goal_width
  FieldParams params;      // the numbers it was built from

  // Centre of the goal the team defends, in its team frame: (-half_length, 0).
  Vec2 home_goal() const { return {-half_length, 0}; }
  // Centre of the goal the team attacks, in its team frame: (+half_length, 0).
  Vec2 opponent_goal() const { return {half_length, 0}; }
  // True if p (team frame) lies inside the team's own penalty area grown by `margin`.
  bool in_own_penalty_area(Vec2 p, double margin = 0) const;
  // p limited to the rectangle shrunk by `margin` from every line.
  Vec2 clamp_inside(Vec2 p, double margin) const;
  // True if p is within the lines (the ball is in play).
  bool inside(Vec2 p, double ball_radius) const;
};

}  // namespace horde::soccer
