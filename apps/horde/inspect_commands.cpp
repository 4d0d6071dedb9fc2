// horde check, print-config and diff: commands that read configs and registries and
// write nothing but their output.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "apps/horde/check_report.h"
#include "apps/horde/commands.h"
#include "apps/horde/sample_evaluation.h"
#include "apps/horde/load_horde.h"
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

}  // namespace

int check_command(const CommandLine& c) {
  LoadedHorde loaded = load_horde(c.positional[0], c.overrides, true);
  if (!loaded.ok()) return report_errors(loaded);
  if (loaded.compiled.model) {
    const auto problems = evaluate_on_sample_state(*loaded.compiled.model, *loaded.compiled.environment);
    for (const std::string& p : problems) std::cerr << c.positional[0] << ": error: on a sample state: " << p << "\n";
    if (!problems.empty()) return 2;
  }
  write_check_report(c.positional[0], loaded, std::cout);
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
  const std::vector<std::string> none;
  LoadedHorde a = load_horde(diff_side(c.positional[0]), c.side == "b" ? none : c.overrides, false);
  LoadedHorde b = load_horde(diff_side(c.positional[1]), c.side == "a" ? none : c.overrides, false);
  if (!a.ok()) return report_errors(a);
  if (!b.ok()) return report_errors(b);
  const auto lines = diff_specs(a.config.spec, b.config.spec);
  for (const auto& line : lines) std::cout << line << "\n";
  if (lines.empty()) std::cout << "no differences\n";
  return lines.empty() ? 0 : 1;  // as diff(1): 0 equal, 1 different, 2 bad input
}

}  // namespace horde
