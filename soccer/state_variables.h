// The paper's state variables (section 4.3), from one agent's own world model, team frame:
//   |hb|, |bo|, angle(h b o);
//   for teammates i = n_start..n_end (uniform numbers; the agent itself included if in range):
//     |a_i b|, angle(y_i a_i b), angle(a_i b x);
//   for the m_max opponents nearest the ball: |c_j b|, angle(c_j b x).
// Angles are signed in (-pi, pi] and mapped to [-pi/2, pi/2] by halving. Unknown players
// count as far away (the field diagonal) at angle 0.
#pragma once

#include <string>
#include <vector>

namespace horde::soccer {

// The game whose world models are read (game.h).
class Game;

// Largest count: 11 teammates and 11 opponents.
inline constexpr int kMaxStateVariables = 3 + 3 * 11 + 2 * 11;

// Which teammates and how many opponents.
struct StateVariableConfig {
  int n_start = 1;  // first teammate uniform number
  int n_end = 3;    // last teammate uniform number
  int m_max = 3;    // opponents considered
};

// 3 + 3 (n_end - n_start + 1) + 2 m_max.
int state_variable_count(const StateVariableConfig& config);
// Throws std::invalid_argument unless 1 <= n_start <= n_end <= team_size and 0 <= m_max <= team_size.
void validate_state_variables(const StateVariableConfig& config, int team_size);
// Names in order: "hb", "bo", "hbo", "a2b", "y2a2b", "a2bx", ..., "c1b", "c1bx", ...
std::vector<std::string> state_variable_names(const StateVariableConfig& config);
// Writes the variables of player g (global index) into out[0..count); returns the count.
int extract_state_variables(const Game& game, int g, const StateVariableConfig& config, double* out);

}  // namespace horde::soccer
