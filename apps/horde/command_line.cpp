#include "apps/horde/command_line.h"

#include <algorithm>
#include <sstream>

#include "apps/horde/commands.h"
#include "apps/horde/multirun.h"
#include "apps/horde/whole_number.h"

namespace horde {
namespace {

bool is_override(const std::string& arg) {
  if (arg.empty()) return false;
  if (arg[0] == '~') return arg.size() > 1;
  return arg.find('=') != std::string::npos && arg[0] != '-';
}

std::size_t parse_count(const std::string& flag, const std::string& text) {
  const std::optional<long long> value = whole_number(text);
  if (!value || *value < 1) throw UsageError(flag + ": expected an integer >= 1, got '" + text + "'");
  return static_cast<std::size_t>(*value);
}

std::size_t parse_index(const std::string& flag, const std::string& text) {
  if (text == "0") return 0;
  try {
    return parse_count(flag, text);
  } catch (const UsageError&) {
    throw UsageError(flag + ": expected an integer >= 0, got '" + text + "'");
  }
}

// "OPTION goes with COMMANDS" when `row` does not take `option` (the table says which do).
void check_taken(const Subcommand& row, bool given, const std::string& option, const std::string& what,
                 const std::string& why = "") {
  if (given && !row.takes(option)) throw UsageError(what + " with " + commands_taking(option) + why);
}

// The row's positional count (and overrides, when it refuses them): its wrong_args message.
void check_arguments(const Subcommand& row, const CommandLine& c) {
  if (row.wrong_args.empty()) return;
  const std::size_t n = c.positional.size();
  const bool refused = row.overrides == Subcommand::Overrides::refused && !c.overrides.empty();
  if (n >= row.min_args && n <= row.max_args && !refused) return;
  std::string message = row.wrong_args;
  if (const auto at = message.find("{count}"); at != std::string::npos) message.replace(at, 7, std::to_string(n));
  throw UsageError(message);
}

// The checks of the sweep-related commands and options.
void check_sweep_options(const Subcommand& row, const CommandLine& c) {
  const bool sweeping = c.command == "sweep" || (c.command == "run" && c.multirun);
  if (c.jobs && !sweeping) throw UsageError("--jobs goes with sweep (or run -m)");
  if (!c.emit.empty() && !sweeping) throw UsageError("--emit goes with sweep");
  check_taken(row, c.index.has_value(), "--index", "--index goes");
  check_taken(row, c.multirun, "-m", "-m goes");
  if (sweeping && c.resume.empty() && c.positional.size() != 1)
    throw UsageError(c.command + ": expected one SWEEP file or BASE config, got " + std::to_string(c.positional.size()));
  if (sweeping && !c.resume.empty() && !c.positional.empty())
    throw UsageError("sweep --resume DIR: expected no other file, got '" + c.positional[0] + "'");
  if (sweeping && !c.resume.empty() && (!c.overrides.empty() || !c.out.empty() || !c.emit.empty()))
    throw UsageError("sweep --resume DIR: the sweep continues as recorded in DIR (no overrides, --out or --emit)");
  if (c.command == "run-cell" && (c.positional.size() != 1 || !c.index))
    throw UsageError("run-cell: expected MANIFEST --index I");
}

// "run, sweep, run-cell, ..., list, help, --version": what may follow `horde`.
std::string command_names() {
  std::string names;
  for (const Subcommand& s : subcommands()) names += (names.empty() ? "" : ", ") + (s.name == "version" ? "--version" : s.name);
  return names;
}

bool is_help_flag(const std::string& arg) { return arg == "--help" || arg == "-h"; }

}  // namespace

CommandLine parse_command_line(int argc, char** argv) {
  CommandLine c;
  if (argc < 2) throw UsageError("missing command");
  c.command = argv[1];
  if (is_help_flag(c.command)) c.command = "help";
  if (c.command == "--version") c.command = "version";
  const Subcommand* found = find_subcommand(c.command);
  if (!found) throw UsageError("unknown command '" + c.command + "' (expected one of: " + command_names() + ")");
  const Subcommand& row = *found;
  c.args.assign(argv, argv + argc);
  // COMMAND --help, wherever it stands: that command's help, whatever else the line holds.
  for (int i = 2; i < argc; ++i) {
    if (!is_help_flag(argv[i]) || c.command == "help") continue;
    c.help = true;
    return c;
  }
  if (c.command == "help" || c.command == "version") {
    if (c.command == "help" && argc == 3 && is_help_flag(argv[2])) return c;
    if (argc > 3 || (argc == 3 && (c.command == "version" ||
                                   !find_subcommand(argv[2]))))
      throw UsageError(c.command == "version" ? "--version takes no arguments"
                                              : "help: expected at most one COMMAND, got '" + std::string(argv[2]) + "'");
    if (argc == 3) c.positional.push_back(argv[2]);
    return c;
  }
  bool out_given = false;
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](const std::string& flag) -> std::string {
      const auto eq = arg.find('=');
      if (eq != std::string::npos) return arg.substr(eq + 1);
      if (i + 1 >= argc) throw UsageError(flag + ": missing value");
      return argv[++i];
    };
    auto flag_is = [&](const char* name) { return arg == name || arg.rfind(std::string(name) + "=", 0) == 0; };
    if (flag_is("--out")) {
      c.out = value("--out");
      if (c.out.empty()) throw UsageError("--out: expected a folder (or a file for plot), got an empty name");
      out_given = true;
    } else if (flag_is("--resume")) {
      c.resume = value("--resume");
    } else if (flag_is("--threads")) {
      c.threads = parse_count("--threads", value("--threads"));
    } else if (flag_is("--jobs")) {
      c.jobs = parse_count("--jobs", value("--jobs"));
    } else if (flag_is("--emit")) {
      c.emit = value("--emit");
    } else if (flag_is("--index")) {
      c.index = parse_index("--index", value("--index"));
    } else if (arg == "-m" || arg == "--multirun") {
      c.multirun = true;
    } else if (flag_is("--metric")) {
      c.metric = value("--metric");
    } else if (flag_is("--side")) {
      c.side = value("--side");
      if (c.side != "a" && c.side != "b" && c.side != "both")
        throw UsageError("--side: expected a, b or both (the side of `diff A B` the overrides apply to), got '" + c.side +
                         "'");
    } else if (flag_is("--games")) {
      c.games = parse_count("--games", value("--games"));
    } else if (flag_is("--first-game")) {
      c.first_game = parse_count("--first-game", value("--first-game"));
    } else if (flag_is("--policy")) {
      c.policy = value("--policy");
    } else if (flag_is("--agents-from")) {
      std::istringstream list(value("--agents-from"));
      for (std::string folder; std::getline(list, folder, ',');) c.agents_from.push_back(folder);
      if (c.agents_from.empty() || std::find(c.agents_from.begin(), c.agents_from.end(), "") != c.agents_from.end())
        throw UsageError("--agents-from: expected run folders separated by commas (one per learning agent, in slot "
                         "order), got an empty name");
    } else if (arg == "--provenance") {
      c.provenance = true;
    } else if (arg == "--quiet" || arg == "-q") {
      c.quiet = true;
    } else if (arg.rfind("--", 0) == 0 || (arg.size() > 1 && arg[0] == '-')) {
      throw UsageError("unknown option '" + arg + "'");
    } else if (is_override(arg)) {
      c.overrides.push_back(arg);
    } else {
      c.positional.push_back(arg);
    }
  }
  check_taken(row, out_given, "--out", "--out goes", " (" + c.command + " writes no files)");
  check_sweep_options(row, c);
  if (!c.resume.empty() && c.command == "sweep") return c;
  if (c.command == "run" && c.multirun) {
    if (!c.resume.empty()) throw UsageError("run -m: use sweep --resume DIR to continue a sweep");
    return c;
  }
  if (!c.resume.empty()) {
    check_taken(row, true, "--resume", "--resume goes");
    if (!c.positional.empty())
      throw UsageError("run --resume DIR: expected no CONFIG (the run continues with the config recorded in DIR), got '" +
                       c.positional[0] + "'");
    for (const std::string& o : c.overrides)
      if (!extends_run(o))
        throw UsageError("run --resume DIR: the run continues with the config recorded in DIR; the only overrides "
                         "allowed make it longer (run.steps=N, run.episodes=N, environment.games=N), got '" + o + "'");
  }
  check_taken(row, !c.metric.empty(), "--metric", "--metric goes");
  check_taken(row, c.games || c.first_game, "--games", "--games and --first-game go");
  check_taken(row, !c.policy.empty(), "--policy", "--policy goes");
  if (c.resume.empty()) check_arguments(row, c);  // a resumed run takes its config from the folder
  check_taken(row, c.side != "both", "--side", "--side goes");
  check_taken(row, !c.agents_from.empty(), "--agents-from", "--agents-from goes");
  const bool list_keys = c.command == "list" && !c.positional.empty() && c.positional[0] == "keys";
  if (list_keys && c.positional.size() != 2) throw UsageError("list keys: expected one CONFIG file");
  if (c.command == "list" && !list_keys && (c.positional.size() > 1 || !c.overrides.empty()))
    throw UsageError("list: expected at most one SECTION");
  if (!c.out.empty() && !c.resume.empty()) throw UsageError("--out and --resume exclude each other");
  check_taken(row, c.provenance, "--provenance", "--provenance goes");
  return c;
}

bool extends_run(const std::string& override_text) {
  const auto parts = split_override(override_text);
  if (!parts) return false;
  const std::string& key = parts->first;
  return key == "run.steps" || key == "run.episodes" || key == "environment.games";
}

}  // namespace horde
