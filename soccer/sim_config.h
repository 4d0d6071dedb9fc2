// Loading SimParams from YAML (configs/soccer/sim.yaml) and from key=value overrides, and
// writing them back as canonical YAML. Errors name the file, line and key (ConfigError).
#pragma once

#include <string>
#include <string_view>

#include "soccer/params.h"

namespace horde::soccer {

// Reads a YAML file of parameter sections over the defaults; unknown keys and bad values throw.
SimParams load_sim_params(const std::string& path);

// Same, from YAML text; `source_name` stands for the file name in error messages.
SimParams parse_sim_params(const std::string& yaml_text, const std::string& source_name);

// Applies YAML text over `p` (keys not given keep their value).
void apply_sim_yaml(SimParams& p, const std::string& yaml_text, const std::string& source_name);

// Applies one "section.key=value" override, e.g. "ball.roll_tau=0.9".
void apply_sim_override(SimParams& p, std::string_view assignment);

// Canonical YAML of every parameter (the format of configs/soccer/sim.yaml, without comments).
std::string sim_params_yaml(const SimParams& p);

}  // namespace horde::soccer
