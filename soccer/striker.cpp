#include "soccer/striker.h"

#include <algorithm>
#include <cmath>

namespace horde::soccer {

StrikerCost::StrikerCost(const StrikerParams& striker, const PlayerParams& player)
    : p_(striker), speed_(player.forward_speed), reach_(player.radius) {}

double StrikerCost::cost(const WorldModel& wm, bool fallen, int cycle, int recent_cycles) const {
  const Vec2 to_ball = wm.ball.pos - wm.self_pos;
  const double d = norm(to_ball);
  double seconds = std::max(0.0, d - reach_) / speed_;
  seconds += std::fabs(wrap_angle(angle_of(to_ball) - wm.self_heading)) * p_.turn_seconds_per_rad * (d > 0.3 ? 1 : 0);
  // Being between the ball and the opponent goal means walking around the ball first.
  const double ahead = wm.self_pos.x - wm.ball.pos.x;
  if (ahead > 0) seconds += p_.wrong_side_penalty_seconds * clamp(ahead / 1.0, 0, 1);
  // Opponents near the ball on my side of it block my approach.
  const double r2 = p_.opponent_radius * p_.opponent_radius;
  for (const OpponentBelief& o : wm.opponents) {
    if (cycle - o.seen_cycle > recent_cycles) continue;
    const Vec2 ob = o.pos - wm.ball.pos;
    if (norm2(ob) < r2 && dot(ob, -to_ball) > 0) seconds += p_.opponent_penalty_seconds;
  }
  if (fallen) seconds += p_.fallen_penalty_seconds;
  return seconds;
}

int select_striker(const double* costs, const bool* available, int n, int current, double hysteresis) {
  int best = -1;
  double best_cost = 0;
  for (int k = 0; k < n; ++k) {
    if (!available[k]) continue;
    const double c = costs[k] - (k == current ? hysteresis : 0.0);
    if (best < 0 || c < best_cost) {
      best = k;
      best_cost = c;
    }
  }
  return best;
}

}  // namespace horde::soccer
