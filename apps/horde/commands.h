// The `horde` subcommands. Each returns the process exit status: 0 success, 1 a run that
// failed (divergence, runtime error, interrupt), 2 bad input (command line, config, Lua).
#pragma once

#include <iosfwd>

#include "apps/horde/command_line.h"

namespace horde {

int run_command(const CommandLine& c);           // horde run
int evaluate_command(const CommandLine& c);      // horde evaluate
int plot_command(const CommandLine& c);          // horde plot
int check_command(const CommandLine& c);         // horde check
int print_config_command(const CommandLine& c);  // horde print-config
int diff_command(const CommandLine& c);          // horde diff
int list_command(const CommandLine& c);          // horde list

}  // namespace horde
