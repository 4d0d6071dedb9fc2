// The simulator parameters written back as YAML: the run record's copy of what a series was
// played with (sim.yaml in a series folder). Reading them is the DSL's job: every parameter is
// a key of the soccer_roles environment (`environment.sim.ball.roll_tau`, soccer/soccer_roles.h),
// with the defaults of configs/soccer/sim.yaml and the ranges of soccer/param_table.cpp.
#pragma once

#include <string>

#include "soccer/params.h"

namespace horde::soccer {

// Every parameter as YAML sections (the layout of configs/soccer/sim.yaml under environment.sim,
// without comments), numbers in round-trip precision.
std::string sim_params_yaml(const SimParams& p);

}  // namespace horde::soccer
