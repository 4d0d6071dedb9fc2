// A match configuration file (configs/soccer/match_*.yaml): which simulator parameters, who
// plays whom at what size, how many games with which seed, and the state variables a
// learning team would see. Unknown keys and bad values are errors naming file:line.
#pragma once

#include <string>
#include <string_view>

#include "soccer/match.h"
#include "soccer/params.h"
#include "soccer/state_variables.h"

namespace horde::soccer {

// Everything a match file says.
struct MatchConfig {
  std::string sim_path = "configs/soccer/sim.yaml";  // simulator parameters (relative to the working directory)
  SimParams sim;                  // loaded from sim_path, then the file's `sim_overrides`
  MatchSetup setup;               // teams, size, games, seed
  StateVariableConfig variables;  // state variables for a learning team
};

// Reads a match file; `sim:` is loaded too (relative paths: working directory first, then
// the match file's directory). Throws ConfigError.
MatchConfig load_match_config(const std::string& path);
// Same from text; `source_name` stands for the file in messages, `base_dir` for relative paths.
MatchConfig parse_match_config(const std::string& yaml_text, const std::string& source_name, const std::string& base_dir);
// Applies "key=value" to a loaded config: games, seed, first_game, left, right, team_size,
// n_start, n_end, m_max, or a simulator parameter "sim.section.key". Throws ConfigError.
void apply_match_override(MatchConfig& config, std::string_view assignment);

}  // namespace horde::soccer
