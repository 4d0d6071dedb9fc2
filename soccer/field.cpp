#include "soccer/field.h"

namespace horde::soccer {

Field::Field(const FieldParams& p)
    : half_length(p.length / 2), half_width(p.width / 2), half_goal_width(p.goal_width / 2), params(p) {}

bool Field::in_own_penalty_area(Vec2 p, double margin) const {
  return p.x <= -half_length + params.penalty_depth + margin && p.x >= -half_length - margin &&
         p.y >= -params.penalty_width / 2 - margin && p.y <= params.penalty_width / 2 + margin;
}

Vec2 Field::clamp_inside(Vec2 p, double margin) const {
  return {clamp(p.x, -half_length + margin, half_length - margin), clamp(p.y, -half_width + margin, half_width - margin)};
}

bool Field::inside(Vec2 p, double ball_radius) const {
  return p.x >= -half_length - ball_radius && p.x <= half_length + ball_radius && p.y >= -half_width - ball_radius &&
         p.y <= half_width + ball_radius;
}

}  // namespace horde::soccer
