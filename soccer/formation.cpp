#include "soccer/formation.h"

#include <algorithm>
#include <cmath>

namespace horde::soccer {

Formation::Formation(const FormationParams& p, const Field& field) : p_(p), field_(field) {}

std::array<double, 2> Formation::widths(double distance_to_home) const {
  const double t = clamp(distance_to_home / p_.spread_distance, 0, 1);
  return {p_.wing_width_near + (p_.wing_width_far - p_.wing_width_near) * t,
          p_.back_width_near + (p_.back_width_far - p_.back_width_near) * t};
}

Vec2 Formation::raw_target(Role r, const FormationInput& in) const {
  const Vec2 b = in.ball;
  const Vec2 home = field_.home_goal();
  const Vec2 to_ball = b - home;
  const double d = norm(to_ball);
  const Vec2 u = unit(to_ball);
  const Vec2 n = left_normal(u);
  switch (r) {
    case Role::kSK:
    case Role::kGKSK: return b;
    case Role::kFL: return b + Vec2{0, p_.forward_offset};
    case Role::kFR: return b - Vec2{0, p_.forward_offset};
    case Role::kEX1L: return b + Vec2{0, p_.extended_offset};
    case Role::kEX1R: return b - Vec2{0, p_.extended_offset};
    case Role::kST: return {b.x - p_.stopper_back, b.y};
    case Role::kEX1M: {
      if (!in.has_block_opponent) return b - u * (p_.wing_depth_max * 0.75);
      const Vec2 c = in.block_opponent;
      return c + unit(home - c) * p_.block_distance;
    }
    case Role::kWM:
    case Role::kWL:
    case Role::kWR: {
      const Vec2 wm = b - u * std::min(p_.wing_depth_max, p_.wing_depth_factor * d);
      const double w = widths(d)[0];
      return r == Role::kWM ? wm : (r == Role::kWL ? wm + n * w : wm - n * w);
    }
    case Role::kBM:
    case Role::kBL:
    case Role::kBR: {
      const Vec2 bm = b - u * std::min(p_.back_depth_max, p_.back_depth_factor * d);
      const double w = widths(d)[1];
      return r == Role::kBM ? bm : (r == Role::kBL ? bm + n * w : bm - n * w);
    }
    case Role::kGK: {
      const Vec2 g = home + u * p_.goalie_distance;
      return {g.x, clamp(g.y, -field_.half_goal_width, field_.half_goal_width)};
    }
  }
  return b;
}

Vec2 Formation::target(Role r, const FormationInput& in) const {
  Vec2 t = field_.clamp_inside(raw_target(r, in), p_.field_margin);
  if (r != Role::kSK && r != Role::kGKSK && r != Role::kGK)
    t.x = std::max(t.x, -field_.half_length + p_.goal_line_margin);
  return t;
}

RoleTargets Formation::targets(const FormationInput& in) const {
  RoleTargets out;
  for (int i = 0; i < kRoleCount; ++i) out[i] = target(static_cast<Role>(i), in);
  return out;
}

Vec2 Formation::resolve_conflict(Vec2 target, Vec2 self, const Vec2* others, int n, Vec2 ball) const {
  const double r2 = p_.conflict_radius * p_.conflict_radius;
  const double mine = norm2(self - target);
  for (int i = 0; i < n; ++i) {
    const double theirs = norm2(others[i] - target);
    if (theirs < r2 && theirs < mine) {
      const Vec2 side = left_normal(unit(ball - field_.home_goal()));
      const double sign = dot(others[i] - target, side) > 0 ? -1.0 : 1.0;
      return field_.clamp_inside(target + side * (sign * p_.conflict_offset), p_.field_margin);
    }
  }
  return target;
}

bool Formation::goalie_should_strike(Vec2 ball) const {
  return field_.in_own_penalty_area(ball, p_.goalie_striker_margin);
}

Vec2 Formation::keep_clear(Vec2 target, Vec2 centre, double radius) {
  const Vec2 d = target - centre;
  const double n2 = norm2(d);
  if (n2 >= radius * radius) return target;
  if (n2 < 1e-12) return centre + Vec2{-radius, 0};
  return centre + d * (radius / std::sqrt(n2));
}

}  // namespace horde::soccer
