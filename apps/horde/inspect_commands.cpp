// horde check, print-config and diff: commands that read configs and registries and
// write nothing but their output.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "apps/horde/commands.h"
#include "apps/horde/sample_evaluation.h"
#include "apps/horde/load_horde.h"
#include "apps/horde/memory_estimate.h"
#include "core/horde/builders.h"
#include "dsl/canonical_yaml.h"
#include "dsl/spec_diff.h"
#include "soccer/soccer_roles.h"

namespace horde {
namespace {

// Prints the diagnostics of a failed load to stderr; returns 2.
int report_errors(const LoadedHorde& loaded) {
  std::cerr << loaded.config.diagnostics.report();
  return 2;
}

std::string megabytes(double bytes) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << bytes / (1024.0 * 1024.0) << " MiB";
  return out.str();
}

// The series a soccer_roles config plays.
void print_series(const soccer::SoccerRolesEnvironment& env) {
  const soccer::RoleSeriesConfig& c = env.config();
  std::cout << "series: " << c.games << " games, " << c.team_size << "v" << c.team_size << ", " << c.team
            << " against ";
  for (std::size_t k = 0; k < c.opponents.size(); ++k) std::cout << (k ? ", " : "") << c.opponents[k];
  if (c.opponents.size() > 1) std::cout << " (round robin by game)";
  std::cout << "; " << env.state_variables() << " state variables";
  if (c.learning())
    std::cout << "; " << c.team_size - 1 << " learning agents, each its own Horde of the demons below"
              << (c.parameter_sharing ? ", all updating one set of weights (parameter sharing)" : "");
  std::cout << "\n";
}

}  // namespace

int check_command(const CommandLine& c) {
  LoadedHorde loaded = load_horde(c.positional[0], c.overrides, true);
  if (!loaded.ok()) return report_errors(loaded);
  if (loaded.compiled.model) {
    const auto problems = evaluate_on_sample_state(*loaded.compiled.model, *loaded.compiled.environment);
    for (const std::string& p : problems) std::cerr << c.positional[0] << ": error: on a sample state: " << p << "\n";
    if (!problems.empty()) return 2;
  }
  const Environment& env = *loaded.compiled.environment;
  std::cout << c.positional[0] << ": ok\n";
  std::cout << "environment: " << env.name() << " (" << env.signals().size() << " signals, " << env.num_actions()
            << " actions)\n";
  const auto* soccer = dynamic_cast<const soccer::SoccerRolesEnvironment*>(&env);
  if (soccer) print_series(*soccer);
  if (!loaded.compiled.model) {
    std::cout << "demons: none (the environment plays on its own)\n";
    return 0;
  }
  const HordeModel& m = *loaded.compiled.model;
  std::cout << "signals: " << m.signal_names().size() << " (" << loaded.compiled.derived_signals
            << " derived from function slots, each computed once per step)\n";
  std::cout << "feature maps: " << m.feature_maps().size() << "\n";
  for (const auto& f : m.feature_maps())
    std::cout << "  " << f.name << ": " << f.map->max_active() << " active of " << f.map->memory() << "\n";
  std::map<std::string, int> kinds;
  for (const auto& d : m.demons()) ++kinds[learner_kind_name(d.decl.learner)];
  std::cout << "demons: " << m.demons().size() << " (";
  bool first = true;
  for (const auto& [k, n] : kinds) {
    std::cout << (first ? "" : ", ") << n << " " << k;
    first = false;
  }
  std::cout << ")\n";
  double bytes = 0;
  std::cout << "banks: " << m.banks().size() << "\n";
  for (std::size_t b = 0; b < m.banks().size(); ++b) {
    const CompiledBank& bank = m.banks()[b];
    const double reserved = bank_bytes(m, b);
    bytes += reserved;
    std::cout << "  bank " << b << ": " << bank.demons.size() << " "
              << (bank.kind == PredictionKind::gtd ? "gtd" : bank.kind == PredictionKind::td ? "td" : "emphatic_td")
              << " demons over '" << m.feature_maps()[bank.features].name << "', " << bank.columns.size()
              << " trace column(s), weights and traces " << megabytes(reserved)
              << " reserved (resident only where touched)\n";
  }
  for (Index id : m.solo_demons()) {
    const CompiledDemon& d = m.demons()[id];
    const double b = solo_bytes(m, id);
    bytes += b;
    std::cout << "  solo " << learner_kind_name(d.decl.learner) << " demon '" << d.decl.name << "': " << megabytes(b)
              << "\n";
  }
  std::cout << "policies: " << m.policies().size() << ", behaviour '" << m.policies()[m.behaviour()].decl.name
            << "'\n";
  std::cout << "weight memory: " << megabytes(bytes) << " reserved at most (weights and traces)";
  if (soccer) {
    const int agents = soccer->config().team_size - 1;
    if (soccer->config().parameter_sharing)
      std::cout << ", one set shared by the " << agents << " learning agents (parameter sharing)";
    else
      std::cout << " per learning agent, " << megabytes(bytes * agents) << " for the " << agents << " agents";
  }
  std::cout << "\n";
  return 0;
}

int print_config_command(const CommandLine& c) {
  LoadedHorde loaded = load_horde(c.positional[0], c.overrides, false);
  if (!loaded.ok()) return report_errors(loaded);
  PrintOptions options;
  options.provenance = c.provenance;
  std::cout << print_yaml(loaded.config.spec, options);
  return 0;
}

namespace {

// The config a diff side names: a config file, or a run folder's recorded config.yaml.
std::string diff_side(const std::string& path) {
  if (!std::filesystem::is_directory(path)) return path;
  const std::filesystem::path recorded = std::filesystem::path(path) / "config.yaml";
  if (!std::filesystem::exists(recorded)) throw UsageError(path + ": a folder without config.yaml is not a run folder");
  return recorded.string();
}

}  // namespace

int diff_command(const CommandLine& c) {
  LoadedHorde a = load_horde(diff_side(c.positional[0]), c.overrides, false);
  LoadedHorde b = load_horde(diff_side(c.positional[1]), c.overrides, false);
  if (!a.ok()) return report_errors(a);
  if (!b.ok()) return report_errors(b);
  const auto lines = diff_specs(a.config.spec, b.config.spec);
  for (const auto& line : lines) std::cout << line << "\n";
  if (lines.empty()) std::cout << "no differences\n";
  return lines.empty() ? 0 : 1;  // as diff(1): 0 equal, 1 different, 2 bad input
}

}  // namespace horde
