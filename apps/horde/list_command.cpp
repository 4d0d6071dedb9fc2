// horde list: the registered types with their parameters, the `run:` keys of the config
// schema, and (`list keys CONFIG`) every key path of one resolved config, which the bash
// completion offers after a config file.
#include <algorithm>
#include <iostream>
#include <sstream>

#include "answers/answer_functions.h"
#include "apps/horde/commands.h"
#include "apps/horde/load_horde.h"
#include "core/horde/builders.h"
#include "dsl/canonical_yaml.h"
#include "dsl/horde_schema.h"
#include "dsl/standard_registries.h"
#include "questions/question_functions.h"

namespace horde {
namespace {

// The sections `horde list SECTION` knows, in the order `horde list` prints them.
const std::vector<std::string> kSections = {"learners", "policies",     "questions", "answers",
                                            "features", "environments", "run"};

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

// What a schema accepts, in a few words: "an integer >= 0", "a list of one of: a, b".
std::string schema_type(const Schema& schema) {
  if (schema.kind() == Schema::Kind::list) return "a list of " + schema_type(schema.element());
  return schema.expected();
}

// The keys of a record schema, one line each (type, default, doc), maps indented below their key.
void list_record(const Schema& record, const std::string& indent, std::ostream& out) {
  for (const Field& field : record.fields()) {
    out << indent << field.key << " (" << schema_type(field.schema);
    if (field.presence == Field::Presence::required) out << ", required";
    const bool nested = field.schema.kind() == Schema::Kind::record;
    if (field.presence == Field::Presence::defaulted && !nested) out << ", default " << print_flow(field.default_value);
    out << "): " << field.doc << "\n";
    if (nested) list_record(field.schema, indent + "    ", out);
  }
}

// The `run:` section of the config schema, as `horde list` prints a type's parameters.
void list_run_keys(std::ostream& out) {
  const Schema config = horde_config_schema(standard_registries(), nullptr);
  const auto& fields = config.fields();
  const auto run = std::find_if(fields.begin(), fields.end(), [](const Field& f) { return f.key == "run"; });
  out << "run (the keys of a config's run: section):\n";
  list_record(run->schema, "  ", out);
}

// Every key path below `node` (maps by key, named list elements by name, other list elements
// by index), each on its own line after `prefix`.
void list_key_paths(const Spec& node, const std::string& prefix, std::ostream& out) {
  if (!prefix.empty()) out << prefix << "\n";
  const std::string lead = prefix.empty() ? "" : prefix + ".";
  if (node.is_map()) {
    for (const auto& entry : node.entries()) list_key_paths(entry.value, lead + entry.key, out);
  } else if (node.is_list()) {
    for (std::size_t i = 0; i < node.items().size(); ++i) {
      const Spec& item = node.items()[i];
      const std::string* name = item.element_name();
      const bool plain = name && name->find_first_of(".[]") == std::string::npos;
      list_key_paths(item, plain ? lead + *name : prefix + "[" + (name ? *name : std::to_string(i)) + "]", out);
    }
  }
}

// horde list keys CONFIG [overrides]: the resolved config's key paths; 2 on a config error.
int list_config_keys(const CommandLine& c) {
  if (c.positional.size() != 2) throw UsageError("list keys: expected one CONFIG file");
  LoadedHorde loaded = load_horde(c.positional[1], c.overrides, false);
  if (!loaded.ok()) {
    std::cerr << loaded.config.diagnostics.report();
    return 2;
  }
  list_key_paths(loaded.config.spec, "", std::cout);
  return 0;
}

}  // namespace

int list_command(const CommandLine& c) {
  const std::string section = c.positional.empty() ? "" : c.positional[0];
  if (section == "keys") return list_config_keys(c);
  if (c.positional.size() > 1 || !c.overrides.empty()) throw UsageError("list: expected at most one SECTION");
  if (!section.empty() && std::find(kSections.begin(), kSections.end(), section) == kSections.end())
    throw UsageError("list: unknown section '" + section +
                     "' (expected learners, policies, questions, answers, features, environments, run, or keys CONFIG)");
  auto want = [&](const char* s) { return section.empty() || section == s; };
  if (want("learners")) list_table(learner_types(), "learners", std::cout);
  if (want("policies")) list_table(policy_types(), "policies (targets π and behaviours π_b)", std::cout);
  if (want("questions")) list_table(question_functions(), "questions (γ, r, z)", std::cout);
  if (want("answers")) list_table(answer_functions(), "answers (interest I, λ)", std::cout);
  if (want("features")) list_table(feature_map_types(), "features (φ)", std::cout);
  if (want("environments")) list_table(environment_types(), "environments", std::cout);
  if (want("run")) list_run_keys(std::cout);
  return 0;
}

}  // namespace horde
