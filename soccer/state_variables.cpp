#include "soccer/state_variables.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "soccer/game.h"

namespace horde::soccer {
namespace {

// Signed angle at `pivot` from the ray towards p to the ray towards r, halved into [-pi/2, pi/2].
double angle_at(Vec2 p, Vec2 pivot, Vec2 r) {
  const Vec2 a = p - pivot, b = r - pivot;
  return std::atan2(cross(a, b), dot(a, b)) / 2;
}

}  // namespace

int state_variable_count(const StateVariableConfig& c) { return 3 + 3 * (c.n_end - c.n_start + 1) + 2 * c.m_max; }

void validate_state_variables(const StateVariableConfig& c, int team_size) {
  if (c.n_start < 1 || c.n_start > c.n_end || c.n_end > team_size || c.m_max < 0 || c.m_max > team_size)
    throw std::invalid_argument("state variables: n_start = " + std::to_string(c.n_start) + ", n_end = " +
                                std::to_string(c.n_end) + ", m_max = " + std::to_string(c.m_max) +
                                ": expected 1 <= n_start <= n_end <= team size (" + std::to_string(team_size) +
                                ") and 0 <= m_max <= team size");
}

std::vector<std::string> state_variable_names(const StateVariableConfig& c) {
  std::vector<std::string> names = {"hb", "bo", "hbo"};
  for (int i = c.n_start; i <= c.n_end; ++i) {
    const std::string n = std::to_string(i);
    names.push_back("a" + n + "b");
    names.push_back("y" + n + "a" + n + "b");
    names.push_back("a" + n + "bx");
  }
  for (int j = 1; j <= c.m_max; ++j) {
    const std::string n = std::to_string(j);
    names.push_back("c" + n + "b");
    names.push_back("c" + n + "bx");
  }
  return names;
}

int extract_state_variables(const Game& game, int g, const StateVariableConfig& c, double* out) {
  const WorldModel& wm = game.world_model(g);
  const Field& field = game.field();
  const Vec2 h = field.home_goal(), o = field.opponent_goal(), b = wm.ball.pos;
  const Vec2 x_point = b + Vec2{1, 0};
  const double far = std::hypot(field.params.length, field.params.width);
  int n = 0;
  out[n++] = distance(h, b);
  out[n++] = distance(b, o);
  out[n++] = angle_at(h, b, o);
  const int self = team_slot(g);
  for (int i = c.n_start; i <= c.n_end; ++i) {
    const int k = i - 1;
    const bool me = k == self;
    const TeammateBelief& t = wm.mates[k];
    if (!me && t.pos_cycle == kNever) {
      out[n++] = far;
      out[n++] = 0;
      out[n++] = 0;
      continue;
    }
    const Vec2 a = me ? wm.self_pos : t.pos;
    const double heading = me ? wm.self_heading : t.heading;
    out[n++] = distance(a, b);
    out[n++] = angle_at(a + from_angle(heading), a, b);
    out[n++] = angle_at(a, b, x_point);
  }
  // The m_max known opponents nearest the ball.
  int order[kMaxTeamSize];
  double d2[kMaxTeamSize];
  int known = 0;
  for (int k = 0; k < game.state().team_size; ++k) {
    if (wm.opponents[k].seen_cycle == kNever) continue;
    const double d = norm2(wm.opponents[k].pos - b);
    int j = known++;
    while (j > 0 && d2[j - 1] > d) {
      order[j] = order[j - 1];
      d2[j] = d2[j - 1];
      --j;
    }
    order[j] = k;
    d2[j] = d;
  }
  for (int j = 0; j < c.m_max; ++j) {
    if (j >= known) {
      out[n++] = far;
      out[n++] = 0;
      continue;
    }
    const Vec2 cj = wm.opponents[order[j]].pos;
    out[n++] = distance(cj, b);
    out[n++] = angle_at(cj, b, x_point);
  }
  return n;
}

}  // namespace horde::soccer
