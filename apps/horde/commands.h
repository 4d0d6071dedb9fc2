// The `horde` subcommands. Each returns the process exit status: 0 success, 1 a run that
// failed (divergence, runtime error; diff: the configs differ), 2 bad input (command line,
// config, Lua), 130 a run or sweep stopped by SIGINT/SIGTERM (status "interrupted").
#pragma once

#include <iosfwd>

#include "apps/horde/command_line.h"

namespace horde {

int run_command(const CommandLine& c);           // horde run; 130 when interrupted
int evaluate_command(const CommandLine& c);      // horde evaluate
int plot_command(const CommandLine& c);          // horde plot
int sweep_command(const CommandLine& c);         // horde sweep (and horde run -m); 130 when interrupted
int run_cell_command(const CommandLine& c);      // horde run-cell; 130 when interrupted
int report_command(const CommandLine& c);        // horde report
int check_command(const CommandLine& c);         // horde check
int print_config_command(const CommandLine& c);  // horde print-config
int diff_command(const CommandLine& c);          // horde diff
int list_command(const CommandLine& c);          // horde list
int version_command(const CommandLine& c);       // horde --version

}  // namespace horde
