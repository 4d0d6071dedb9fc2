// Target positions of the primary formation (paper section 4.1, SOCCER.md): every role's
// target from the believed ball b, the home goal H and (EX1M) the opponent closest to the
// agent; clamped inside the field; a conflict offset when a teammate already holds a target.
#pragma once

#include <array>

#include "soccer/field.h"
#include "soccer/params.h"
#include "soccer/roles.h"
#include "soccer/vec2.h"

namespace horde::soccer {

// What targets depend on, in the team frame.
struct FormationInput {
  Vec2 ball;                       // believed ball b
  Vec2 block_opponent;             // the opponent closest to the agent (for EX1M)
  bool has_block_opponent = false; // false if the agent knows of no opponent
};

// Targets of all roles for one situation.
using RoleTargets = std::array<Vec2, kRoleCount>;

// Computes targets; holds only constants.
class Formation {
 public:
  // Keeps the formation parameters and the field.
  Formation(const FormationParams& p, const Field& field);

  // Target of role r before clamping (the paper's formulas).
  Vec2 raw_target(Role r, const FormationInput& in) const;
  // Target of role r, kept inside the field (and in front of the home goal line).
  Vec2 target(Role r, const FormationInput& in) const;
  // Targets of every role.
  RoleTargets targets(const FormationInput& in) const;
  // `target` shifted sideways if a teammate in `others` (count n) is within the conflict
  // radius of it and closer to it than `self`; others exclude self.
  Vec2 resolve_conflict(Vec2 target, Vec2 self, const Vec2* others, int n, Vec2 ball) const;
  // True if the goalie should leave its line and play the ball (GK -> GKSK).
  bool goalie_should_strike(Vec2 ball) const;
  // `target` moved out of the circle of `radius` around `centre` (set pieces, kick-off).
  static Vec2 keep_clear(Vec2 target, Vec2 centre, double radius);
  // The spread widths at distance D from the home goal: {wing, back}.
  std::array<double, 2> widths(double distance_to_home) const;

 private:
  // Parameters and geometry.
  FormationParams p_;
  Field field_;
};

}  // namespace horde::soccer
