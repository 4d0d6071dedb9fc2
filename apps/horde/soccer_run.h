// `horde run` on a soccer match file: the series, its W/D/L and goal difference, a run record.
#pragma once

#include <string>

#include "apps/horde/command_line.h"

namespace horde {

bool is_soccer_match_file(const std::string& path);  // a match_*.yaml (left:, right:, no demons:)
int run_soccer_match(const CommandLine& c);          // plays it; exit status as run_command

}  // namespace horde
