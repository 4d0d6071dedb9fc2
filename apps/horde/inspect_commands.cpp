// horde check, print-config, diff and list: commands that read configs and registries and
// write nothing but their output.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "answers/answer_functions.h"
#include "apps/horde/check_report.h"
#include "apps/horde/commands.h"
#include "apps/horde/load_horde.h"
#include "core/horde/builders.h"
#include "dsl/canonical_yaml.h"
#include "dsl/spec_diff.h"
#include "questions/question_functions.h"
#include "soccer/soccer_roles.h"

namespace horde {
namespace {

// Prints the diagnostics of a failed load to stderr; returns 2.
int report_errors(const LoadedHorde& loaded) {
  std::cerr << loaded.config.diagnostics.report();
  return 2;
}

const char* param_type(ParamSpec::Type t) {
  switch (t) {
    case ParamSpec::Type::number: return "number";
    case ParamSpec::Type::integer: return "integer";
    case ParamSpec::Type::boolean: return "boolean";
    case ParamSpec::Type::text: return "string";
    case ParamSpec::Type::signal: return "signal";
    case ParamSpec::Type::numbers: return "numbers";
    case ParamSpec::Type::signals: return "signals";
    case ParamSpec::Type::records: return "list of maps";
    case ParamSpec::Type::record: return "map";
    case ParamSpec::Type::texts: return "string or list";
  }
  return "?";
}

std::string value_text(const ParamValue& v) {
  std::ostringstream out;
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>) out << (x ? "true" : "false");
        else if constexpr (std::is_same_v<T, double> || std::is_same_v<T, std::int64_t> || std::is_same_v<T, std::string>) out << x;
        else out << "[...]";
      },
      v);
  return out.str();
}

template <class Builder>
void list_table(const TypeTable<Builder>& table, const std::string& section, std::ostream& out) {
  out << section << " (" << table.what() << " types):\n";
  for (const auto& e : table.entries()) {
    out << "  " << e.type << ": " << e.doc << "\n";
    for (const auto& p : e.params) {
      out << "      " << p.name << " (" << param_type(p.type);
      if (p.required) out << ", required";
      else if (p.fallback) out << ", default " << value_text(*p.fallback);
      out << "): " << p.doc << "\n";
      for (const auto& f : p.fields)
        out << "          ." << f.name << " (" << param_type(f.type) << (f.required ? ", required" : "")
            << "): " << f.doc << "\n";
    }
  }
}

}  // namespace

int check_command(const CommandLine& c) {
  LoadedHorde loaded = load_horde(c.positional[0], c.overrides, true);
  if (!loaded.ok()) return report_errors(loaded);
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
  LoadedHorde a = load_horde(diff_side(c.positional[0]), c.overrides, false);
  LoadedHorde b = load_horde(diff_side(c.positional[1]), c.overrides, false);
  if (!a.ok()) return report_errors(a);
  if (!b.ok()) return report_errors(b);
  const auto lines = diff_specs(a.config.spec, b.config.spec);
  for (const auto& line : lines) std::cout << line << "\n";
  if (lines.empty()) std::cout << "no differences\n";
  return lines.empty() ? 0 : 1;  // as diff(1): 0 equal, 1 different, 2 bad input
}

int list_command(const CommandLine& c) {
  const std::string section = c.positional.empty() ? "" : c.positional[0];
  const std::vector<std::string> sections = {"learners", "policies", "questions", "answers", "features", "environments"};
  if (!section.empty() && std::find(sections.begin(), sections.end(), section) == sections.end())
    throw UsageError("list: unknown section '" + section +
                     "' (expected learners, policies, questions, answers, features or environments)");
  auto want = [&](const char* s) { return section.empty() || section == s; };
  if (want("learners")) list_table(learner_types(), "learners", std::cout);
  if (want("policies")) list_table(policy_types(), "policies (targets π and behaviours π_b)", std::cout);
  if (want("questions")) list_table(question_functions(), "questions (γ, r, z)", std::cout);
  if (want("answers")) list_table(answer_functions(), "answers (interest I, λ)", std::cout);
  if (want("features")) list_table(feature_map_types(), "features (φ)", std::cout);
  if (want("environments")) list_table(environment_types(), "environments", std::cout);
  return 0;
}

}  // namespace horde
