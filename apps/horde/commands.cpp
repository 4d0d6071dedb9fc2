// The subcommand table (commands.h): one row per `horde` subcommand, in the order of the help text.
#include "apps/horde/commands.h"

#include <algorithm>
#include <iostream>

namespace horde {
namespace {

using Overrides = Subcommand::Overrides;
constexpr std::size_t kAny = Subcommand::kAny;

// horde run -m is a sweep from the command line.
int run_or_sweep(const CommandLine& c) { return c.multirun ? sweep_command(c) : run_command(c); }

const std::vector<Subcommand> kSubcommands = {
    {"run",
     {"  run CONFIG [overrides] [--out DIR] [--threads N] [--quiet]\n"
      "                         learn every demon of CONFIG; results in <run.record.folder>/<config>/<time>/\n"
      "                         (run.record.folder defaults to runs; or --out DIR); a config error makes no folder\n",
      "  run --resume DIR [run.steps=N | run.episodes=N | environment.games=N] [--threads N] [--quiet]\n"
      "                         continue an interrupted run from its last checkpoint (run.checkpoint_every);\n"
      "                         with a larger length, extend a run that is done\n",
      "  run -m CONFIG key=a,b,c run.seed='range(1,6)' [--jobs N] [--out DIR]\n"
      "                         the same as sweep: one run per combination and seed\n"},
     {"--out", "--resume", "--threads", "--quiet", "-m", "--jobs"},
     Overrides::taken, 1, 1, "run: expected one CONFIG file, got {count}", run_or_sweep},
    {"sweep",
     {"  sweep SWEEP.yaml [--jobs N] [--out DIR]    run every (variant, seed) cell of a sweep file, N at a time,\n"
      "                         into sweeps/<name>/<time>/ (or --out); then print and write the report\n",
      "  sweep BASE.yaml -m key=a,b,c run.seed='range(1,6)' [--jobs N] [--out DIR]\n"
      "                         a sweep from the command line (comma lists, range(a,b[,step]), choice(a,b); grid)\n",
      "  sweep --resume DIR [--jobs N]    rerun only the cells of a sweep folder that are not done\n",
      "  sweep SWEEP.yaml --emit FILE     write the cell list (JSONL) and the sweep folder, run nothing\n"},
     {"--jobs", "--out", "--resume", "--emit", "-m"},
     Overrides::taken, 0, 0, "", sweep_command},
    {"run-cell",
     {"  run-cell MANIFEST --index I      run cell I of a manifest into its sweep folder (Slurm arrays, GNU parallel)\n"},
     {"--index"},
     Overrides::unchecked, 0, 0, "", run_cell_command},
    {"report",
     {"  report DIR [DIR ...] [--out DIR] compare sweep or run folders: mean, sd, 95 % CI, paired t-test vs the base;\n"
      "                         writes report.md, report.csv and curves.png (each variant, mean and 95 % band)\n"},
     {"--out"},
     Overrides::unchecked, 1, kAny, "report: expected one or more sweep or run folders", report_command},
    {"evaluate",
     {"  evaluate RUN_DIR [--games N] [--first-game G] [--policy NAME] [--out DIR]\n"
      "                         play a soccer series' learned roles frozen (no exploration, no learning) on\n"
      "                         held-out games (default 100 from game 1000000) beside its baseline; each agent\n"
      "                         takes the most likely action of the behaviour, or of policy NAME (e.g. greedy)\n",
      "  evaluate RUN_DIR --agents-from DIR1,DIR2,... [--games N] [--first-game G] [--out DIR]\n"
      "                         the same with each learning agent's Horde (slot order) from a finished offline\n"
      "                         replay run of the series' model instead of the series' checkpoint\n"
      "                         (scripts/offline_relearn.sh; default --out RUN_DIR/evaluation_offline)\n"},
     {"--games", "--first-game", "--policy", "--agents-from", "--out"},
     Overrides::refused, 1, 1,
     "evaluate: expected one RUN_DIR (a finished soccer series with a checkpoint) and no overrides", evaluate_command},
    {"plot",
     {"  plot RUN_DIR... [--out FILE.png] [--metric NAME]\n"
      "                         learning curves as PNG (gnuplot): a series' goal difference and win rate per\n"
      "                         bin beside its baseline, else a metrics.csv metric per demon; runs overlaid\n"},
     {"--out", "--metric"},
     Overrides::refused, 1, kAny, "plot: expected one or more RUN_DIRs and no overrides", plot_command},
    {"check",
     {"  check CONFIG [overrides]          validate and show what compiles: demons, feature maps, banks, memory\n"},
     {},
     Overrides::taken, 1, 1, "check: expected one CONFIG file, got {count}", check_command},
    {"print-config",
     {"  print-config CONFIG [overrides] [--provenance]\n"
      "                         the resolved config as canonical YAML (with the origin of every value)\n"},
     {"--provenance"},
     Overrides::taken, 1, 1, "print-config: expected one CONFIG file, got {count}", print_config_command},
    {"diff",
     {"  diff A B [overrides] [--side a|b] key-by-key difference of two resolved configs (files or run folders);\n"
      "                         overrides apply to both sides, or to one with --side (what an override changes:\n"
      "                         diff C C --side b key=value); exits 0 when equal, 1 when they differ, 2 on bad\n"
      "                         input (as diff(1))\n"},
     {"--side"},
     Overrides::taken, 2, 2, "diff: expected two CONFIG files, got {count}", diff_command},
    {"list",
     {"  list [SECTION]                   registered learners, policies, functions, feature maps, environments,\n"
      "                         and the run: keys (SECTION: learners, policies, questions, answers, features,\n"
      "                         environments or run)\n",
      "  list keys CONFIG [overrides]     every key path of the resolved config (for completion and scripts)\n"},
     {},
     Overrides::unchecked, 0, 0, "", list_command},
    {"help",
     {"  help [COMMAND]                   this text (COMMAND --help: that command's lines only)\n"},
     {},
     Overrides::unchecked, 0, 0, "", help_command},
    {"version",
     {"  --version                        the program's version and the git commit it was built from\n"},
     {},
     Overrides::unchecked, 0, 0, "", version_command},
};

const char* const kOverridesHelp =
    "overrides (Hydra style): key=value sets an existing key, +key=value adds one, ++key=value sets or adds,\n"
    "~key deletes; paths are dotted, lists by index or by name: demons.role.answer.lambda=0.4, demons[0].name=x\n";

}  // namespace

bool Subcommand::takes(const std::string& option) const {
  return std::find(options.begin(), options.end(), option) != options.end();
}

const std::vector<Subcommand>& subcommands() { return kSubcommands; }

const Subcommand* find_subcommand(const std::string& name) {
  for (const Subcommand& s : kSubcommands)
    if (s.name == name) return &s;
  return nullptr;
}

std::string commands_taking(const std::string& option) {
  std::vector<std::string> names;
  for (const Subcommand& s : kSubcommands)
    if (s.takes(option)) names.push_back(s.name);
  std::string text;
  for (std::size_t k = 0; k < names.size(); ++k)
    text += (k == 0 ? "" : k + 1 == names.size() ? " or " : ", ") + names[k];
  return text;
}

std::string usage() {
  std::string text = "usage: horde COMMAND [ARGS] [key=value ...] [options]\n\ncommands:\n";
  for (const Subcommand& s : kSubcommands)
    for (const std::string& lines : s.usage) text += lines;
  return text + "\n" + kOverridesHelp;
}

std::string command_usage(const std::string& command) {
  std::string text = "usage:\n";
  const Subcommand* s = find_subcommand(command);
  if (!s) return text;
  for (const std::string& lines : s->usage) text += lines;
  if (s->overrides == Overrides::taken) text += std::string("\n") + kOverridesHelp;
  return text;
}

int help_command(const CommandLine& c) {
  std::cout << (c.positional.empty() ? usage() : command_usage(c.positional[0]));
  return 0;
}

}  // namespace horde
