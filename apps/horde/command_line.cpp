#include "apps/horde/command_line.h"

#include <algorithm>
#include <sstream>

#include "apps/horde/multirun.h"
#include "apps/horde/whole_number.h"

namespace horde {
namespace {

const std::vector<std::string> kCommands = {"run",    "sweep", "run-cell",     "report", "evaluate", "plot",
                                            "check",  "print-config", "diff",   "list",     "help", "version"};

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

// The checks of the sweep-related commands and options.
void check_sweep_options(const CommandLine& c) {
  const bool sweeping = c.command == "sweep" || (c.command == "run" && c.multirun);
  if (c.jobs && !sweeping) throw UsageError("--jobs goes with sweep (or run -m)");
  if (!c.emit.empty() && !sweeping) throw UsageError("--emit goes with sweep");
  if (c.index && c.command != "run-cell") throw UsageError("--index goes with run-cell");
  if (c.multirun && c.command != "run" && c.command != "sweep") throw UsageError("-m goes with run or sweep");
  if (sweeping && c.resume.empty() && c.positional.size() != 1)
    throw UsageError(c.command + ": expected one SWEEP file or BASE config, got " + std::to_string(c.positional.size()));
  if (sweeping && !c.resume.empty() && !c.positional.empty())
    throw UsageError("sweep --resume DIR: expected no other file, got '" + c.positional[0] + "'");
  if (sweeping && !c.resume.empty() && (!c.overrides.empty() || !c.out.empty() || !c.emit.empty()))
    throw UsageError("sweep --resume DIR: the sweep continues as recorded in DIR (no overrides, --out or --emit)");
  if (c.command == "run-cell" && (c.positional.size() != 1 || !c.index))
    throw UsageError("run-cell: expected MANIFEST --index I");
  if (c.command == "report" && c.positional.empty()) throw UsageError("report: expected one or more sweep or run folders");
}

// The help text's command lines: the command each block belongs to, and the block.
const std::vector<std::pair<std::string, std::string>> kUsage = {
    {"run",
     "  run CONFIG [overrides] [--out DIR] [--threads N] [--quiet]\n"
     "                         learn every demon of CONFIG; results in <run.record.folder>/<config>/<time>/\n"
     "                         (run.record.folder defaults to runs; or --out DIR); a config error makes no folder\n"},
    {"run",
     "  run --resume DIR [run.steps=N | run.episodes=N | environment.games=N] [--threads N] [--quiet]\n"
     "                         continue an interrupted run from its last checkpoint (run.checkpoint_every);\n"
     "                         with a larger length, extend a run that is done\n"},
    {"run",
     "  run -m CONFIG key=a,b,c run.seed='range(1,6)' [--jobs N] [--out DIR]\n"
     "                         the same as sweep: one run per combination and seed\n"},
    {"sweep",
     "  sweep SWEEP.yaml [--jobs N] [--out DIR]    run every (variant, seed) cell of a sweep file, N at a time,\n"
     "                         into sweeps/<name>/<time>/ (or --out); then print and write the report\n"},
    {"sweep",
     "  sweep BASE.yaml -m key=a,b,c run.seed='range(1,6)' [--jobs N] [--out DIR]\n"
     "                         a sweep from the command line (comma lists, range(a,b[,step]), choice(a,b); grid)\n"},
    {"sweep", "  sweep --resume DIR [--jobs N]    rerun only the cells of a sweep folder that are not done\n"},
    {"sweep", "  sweep SWEEP.yaml --emit FILE     write the cell list (JSONL) and the sweep folder, run nothing\n"},
    {"run-cell",
     "  run-cell MANIFEST --index I      run cell I of a manifest into its sweep folder (Slurm arrays, GNU parallel)\n"},
    {"report",
     "  report DIR [DIR ...] [--out DIR] compare sweep or run folders: mean, sd, 95 % CI, paired t-test vs the base;\n"
     "                         writes report.md, report.csv and curves.png (each variant, mean and 95 % band)\n"},
    {"evaluate",
     "  evaluate RUN_DIR [--games N] [--first-game G] [--out DIR]\n"
     "                         play a soccer series' learned roles frozen (no exploration, no learning) on\n"
     "                         held-out games (default 100 from game 1000000) beside its baseline\n"},
    {"evaluate",
     "  evaluate RUN_DIR --agents-from DIR1,DIR2,... [--games N] [--first-game G] [--out DIR]\n"
     "                         the same with each learning agent's Horde (slot order) from a finished offline\n"
     "                         replay run of the series' model instead of the series' checkpoint\n"
     "                         (scripts/offline_relearn.sh; default --out RUN_DIR/evaluation_offline)\n"},
    {"plot",
     "  plot RUN_DIR... [--out FILE.png] [--metric NAME]\n"
     "                         learning curves as PNG (gnuplot): a series' goal difference and win rate per\n"
     "                         bin beside its baseline, else a metrics.csv metric per demon; runs overlaid\n"},
    {"check", "  check CONFIG [overrides]          validate and show what compiles: demons, feature maps, banks, memory\n"},
    {"print-config",
     "  print-config CONFIG [overrides] [--provenance]\n"
     "                         the resolved config as canonical YAML (with the origin of every value)\n"},
    {"diff",
     "  diff A B [overrides] [--side a|b] key-by-key difference of two resolved configs (files or run folders);\n"
     "                         overrides apply to both sides, or to one with --side (what an override changes:\n"
     "                         diff C C --side b key=value); exits 0 when equal, 1 when they differ, 2 on bad\n"
     "                         input (as diff(1))\n"},
    {"list", "  list [SECTION]                   registered learners, policies, functions, feature maps, environments,\n"
             "                         and the run: keys (SECTION: learners, policies, questions, answers, features,\n"
             "                         environments or run)\n"},
    {"list", "  list keys CONFIG [overrides]     every key path of the resolved config (for completion and scripts)\n"},
    {"help", "  help [COMMAND]                   this text (COMMAND --help: that command's lines only)\n"},
    {"version", "  --version                        the program's version and the git commit it was built from\n"},
};

const char* const kOverridesHelp =
    "overrides (Hydra style): key=value sets an existing key, +key=value adds one, ++key=value sets or adds,\n"
    "~key deletes; paths are dotted, lists by index or by name: demons.role.answer.lambda=0.4, demons[0].name=x\n";

// Whether a command takes overrides (its help then ends with how to write them).
bool takes_overrides(const std::string& command) {
  return command == "run" || command == "sweep" || command == "check" || command == "print-config" || command == "diff";
}

bool is_help_flag(const std::string& arg) { return arg == "--help" || arg == "-h"; }

}  // namespace

std::string usage() {
  std::string text = "usage: horde COMMAND [ARGS] [key=value ...] [options]\n\ncommands:\n";
  for (const auto& [command, lines] : kUsage) text += lines;
  return text + "\n" + kOverridesHelp;
}

std::string command_usage(const std::string& command) {
  std::string text = "usage:\n";
  for (const auto& [name, lines] : kUsage)
    if (name == command) text += lines;
  if (takes_overrides(command)) text += std::string("\n") + kOverridesHelp;
  return text;
}

CommandLine parse_command_line(int argc, char** argv) {
  CommandLine c;
  if (argc < 2) throw UsageError("missing command");
  c.command = argv[1];
  if (is_help_flag(c.command)) c.command = "help";
  if (c.command == "--version") c.command = "version";
  if (std::find(kCommands.begin(), kCommands.end(), c.command) == kCommands.end())
    throw UsageError("unknown command '" + c.command +
                     "' (expected one of: run, sweep, run-cell, report, evaluate, plot, check, print-config, diff, "
                     "list, help, --version)");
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
                                   std::find(kCommands.begin(), kCommands.end(), argv[2]) == kCommands.end())))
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
  const std::vector<std::string> writes_out = {"run", "sweep", "report", "evaluate", "plot"};
  if (out_given && std::find(writes_out.begin(), writes_out.end(), c.command) == writes_out.end())
    throw UsageError("--out goes with run, sweep, report, evaluate or plot (" + c.command + " writes no files)");
  check_sweep_options(c);
  if (!c.resume.empty() && c.command == "sweep") return c;
  if (c.command == "run" && c.multirun) {
    if (!c.resume.empty()) throw UsageError("run -m: use sweep --resume DIR to continue a sweep");
    return c;
  }
  if (!c.resume.empty()) {
    if (c.command != "run") throw UsageError("--resume goes with run or sweep");
    if (!c.positional.empty())
      throw UsageError("run --resume DIR: expected no CONFIG (the run continues with the config recorded in DIR), got '" +
                       c.positional[0] + "'");
    for (const std::string& o : c.overrides)
      if (!extends_run(o))
        throw UsageError("run --resume DIR: the run continues with the config recorded in DIR; the only overrides "
                         "allowed make it longer (run.steps=N, run.episodes=N, environment.games=N), got '" + o + "'");
  }
  if (!c.metric.empty() && c.command != "plot") throw UsageError("--metric goes with plot");
  if (c.command == "plot" && (c.positional.empty() || !c.overrides.empty()))
    throw UsageError("plot: expected one or more RUN_DIRs and no overrides");
  if ((c.games || c.first_game || !c.agents_from.empty()) && c.command != "evaluate")
    throw UsageError("--games, --first-game and --agents-from go with evaluate");
  if (c.command == "evaluate" && (c.positional.size() != 1 || !c.overrides.empty()))
    throw UsageError("evaluate: expected one RUN_DIR (a finished soccer series with a checkpoint) and no overrides");
  const bool needs_one = c.command == "run" || c.command == "check" || c.command == "print-config";
  if (needs_one && c.positional.size() != 1 && !(c.command == "run" && !c.resume.empty()))
    throw UsageError(c.command + ": expected one CONFIG file, got " + std::to_string(c.positional.size()));
  if (c.side != "both" && c.command != "diff") throw UsageError("--side goes with diff");
  if (c.command == "diff" && c.positional.size() != 2)
    throw UsageError("diff: expected two CONFIG files, got " + std::to_string(c.positional.size()));
  const bool list_keys = c.command == "list" && !c.positional.empty() && c.positional[0] == "keys";
  if (list_keys && c.positional.size() != 2) throw UsageError("list keys: expected one CONFIG file");
  if (c.command == "list" && !list_keys && (c.positional.size() > 1 || !c.overrides.empty()))
    throw UsageError("list: expected at most one SECTION");
  if (!c.out.empty() && !c.resume.empty()) throw UsageError("--out and --resume exclude each other");
  if (c.provenance && c.command != "print-config") throw UsageError("--provenance goes with print-config");
  return c;
}

bool extends_run(const std::string& override_text) {
  const auto parts = split_override(override_text);
  if (!parts) return false;
  const std::string& key = parts->first;
  return key == "run.steps" || key == "run.episodes" || key == "environment.games";
}

}  // namespace horde
