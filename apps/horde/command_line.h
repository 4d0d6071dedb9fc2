// The `horde` command line: a subcommand, its positional arguments, Hydra-style overrides
// (`key=value`, `+key=value`, `++key=value`, `~key`) and --options. Parsing never exits: a
// bad command line is a UsageError whose message names the argument and what was expected.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace horde {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CommandLine {
  std::string command;                 // a name of the subcommand table (commands.h; version: --version)
  bool help = false;                   // COMMAND --help: print that command's usage, run nothing
  std::vector<std::string> args;       // argv as given, the program first (recorded by sweeps)
  std::vector<std::string> positional; // config paths (diff: two), list: a section, report/plot: folders, help: a command
  std::vector<std::string> overrides;  // in command-line order
  std::string out;                     // --out DIR
  std::string resume;                  // --resume DIR
  std::optional<std::size_t> threads;  // --threads N
  bool provenance = false;             // --provenance
  bool quiet = false;                  // --quiet: no progress on stderr
  std::optional<std::size_t> games;    // evaluate --games N
  std::optional<std::size_t> first_game;  // evaluate --first-game G
  std::string policy;                  // evaluate --policy NAME: the policy played frozen (default: the behaviour)
  std::vector<std::string> agents_from;   // evaluate --agents-from DIR1,DIR2,...: one offline run per learning agent
  std::string metric;                  // plot --metric NAME
  std::string side = "both";           // diff --side a|b|both: which side the overrides apply to
  bool multirun = false;               // -m/--multirun: overrides may list values (a,b,c, range(), choice())
  std::optional<std::size_t> jobs;     // --jobs N: cells run at once (sweep; default: the cores)
  std::string emit;                    // --emit FILE: sweep writes its cell list there instead of running it
  std::optional<std::size_t> index;    // --index I: the cell run-cell runs (0-based)
};

// Parses argv[1..]; UsageError on a bad command line.
CommandLine parse_command_line(int argc, char** argv);

// True for an override that only makes a run longer (run.steps, run.episodes, environment.games):
// the ones `run --resume DIR` accepts, to extend a run.
bool extends_run(const std::string& override_text);

}  // namespace horde
