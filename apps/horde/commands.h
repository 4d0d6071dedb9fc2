// The `horde` subcommands and their table (commands.cpp): one row per subcommand names it,
// says what it takes (usage lines, options, positional arguments, overrides) and the function
// that runs it. The parser, the dispatch in main.cpp, the help text (and so the man page,
// help2man's reading of it) and the bash completion's check (tests/apps/completion_table_test)
// all read the table, so a new subcommand is its NAME_command.cpp, its declaration here and
// its row.
//
// Each function returns the process exit status: 0 success, 1 a run that failed (divergence,
// runtime error; diff: the configs differ), 2 bad input (command line, config, Lua), 130 a
// run or sweep stopped by SIGINT/SIGTERM (status "interrupted").
#pragma once

#include <cstddef>
#include <string>
#include <vector>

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
int help_command(const CommandLine& c);          // horde help [COMMAND]
int version_command(const CommandLine& c);       // horde --version

struct Subcommand {
  std::string name;                 // as typed after `horde` (version: `--version`)
  std::vector<std::string> usage;   // its blocks of the help text, in order
  // The options it takes, as completion offers them (--help, which every command takes, aside);
  // the parser refuses --out, --resume, -m, --index, --metric, --games, --first-game, --side
  // and --provenance on a command that does not list them.
  std::vector<std::string> options;
  // taken: key=value overrides, and its help ends with how to write them; refused: an
  // override is a `wrong_args` error; unchecked: the command looks at them itself (list keys)
  // or does not use them (report, run-cell).
  enum class Overrides { taken, refused, unchecked } overrides = Overrides::unchecked;
  // How many positional arguments (max_args kAny: no limit), and the UsageError when the count
  // is outside [min_args, max_args] ("{count}": the count given). An empty message: the
  // command's arguments are checked by the parser's own rules (sweep, run-cell, list, help,
  // version; and run -m, run --resume).
  std::size_t min_args = 0, max_args = 0;
  std::string wrong_args;
  int (*run)(const CommandLine&) = nullptr;  // the exit status, as above

  static constexpr std::size_t kAny = static_cast<std::size_t>(-1);
  bool takes(const std::string& option) const;
};

// Every subcommand, in the order of the help text.
const std::vector<Subcommand>& subcommands();
// The row of `name`; nullptr when there is none.
const Subcommand* find_subcommand(const std::string& name);
// The commands that take `option`, as a phrase: "run, sweep, report, evaluate or plot".
std::string commands_taking(const std::string& option);

// The help text.
std::string usage();
// The usage lines of one command (`horde COMMAND --help`, `horde help COMMAND`).
std::string command_usage(const std::string& command);

}  // namespace horde
