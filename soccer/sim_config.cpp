#include "soccer/sim_config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "soccer/config_error.h"
#include "soccer/param_table.h"

namespace horde::soccer {
namespace {

std::string place(const std::string& source, const YAML::Mark& mark) {
  std::ostringstream out;
  out << source << ":" << mark.line + 1 << ":" << mark.column + 1;
  return out.str();
}

bool parse_double(std::string_view text, double& out) {
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && ptr == end && std::isfinite(out);
}

std::string range_text(const ParamEntry& e) {
  std::ostringstream out;
  if (e.kind == ParamEntry::Kind::kInt) out << "an integer in [" << e.lo << ", " << e.hi << "]";
  else out << "a number in [" << e.lo << ", " << e.hi << "]";
  return out.str();
}

// Sets one entry from its text; returns "" or what was expected.
std::string set_value(const ParamEntry& e, const std::string& text) {
  switch (e.kind) {
    case ParamEntry::Kind::kDouble: {
      double v;
      if (!parse_double(text, v) || v < e.lo || v > e.hi) return range_text(e);
      *static_cast<double*>(e.target) = v;
      return "";
    }
    case ParamEntry::Kind::kInt: {
      double v;
      if (!parse_double(text, v) || v != std::floor(v) || v < e.lo || v > e.hi) return range_text(e);
      *static_cast<int*>(e.target) = static_cast<int>(v);
      return "";
    }
    case ParamEntry::Kind::kBool:
      if (text == "true") *static_cast<bool*>(e.target) = true;
      else if (text == "false") *static_cast<bool*>(e.target) = false;
      else return "true or false";
      return "";
    case ParamEntry::Kind::kPerceptionMode: {
      auto* mode = static_cast<PerceptionMode*>(e.target);
      for (PerceptionMode m : {PerceptionMode::kRealistic, PerceptionMode::kNoiselessCone, PerceptionMode::kFullState}) {
        if (text == perception_mode_name(m)) {
          *mode = m;
          return "";
        }
      }
      return "one of realistic, noiseless-cone, full-state";
    }
  }
  return "a valid value";
}

std::string unknown_key_message(const std::vector<ParamEntry>& table, const std::string& path) {
  std::string msg = "unknown key '" + path + "'";
  const std::string near = closest_param(table, path);
  if (!near.empty()) msg += " (did you mean '" + near + "'?)";
  return msg;
}

void apply_node(SimParams& p, const YAML::Node& root, const std::string& source) {
  if (root.IsNull()) return;
  if (!root.IsMap()) throw ConfigError(place(source, root.Mark()) + ": expected a mapping of parameter sections");
  auto table = param_table(p);
  for (const auto& section : root) {
    const std::string name = section.first.as<std::string>();
    const bool is_section = std::any_of(table.begin(), table.end(),
                                        [&](const ParamEntry& e) { return e.path.rfind(name + ".", 0) == 0; });
    if (!is_section) {
      std::vector<ParamEntry> sections;
      for (const auto& e : table) {
        const std::string s = e.path.substr(0, e.path.find('.'));
        if (sections.empty() || sections.back().path != s) sections.push_back({s, e.kind, nullptr, 0, 0});
      }
      std::string msg = "unknown section '" + name + "'";
      const std::string near = closest_param(sections, name);
      if (!near.empty()) msg += " (did you mean '" + near + "'?)";
      throw ConfigError(place(source, section.first.Mark()) + ": " + msg);
    }
    if (!section.second.IsMap())
      throw ConfigError(place(source, section.first.Mark()) + ": '" + name + "' must be a mapping of parameters");
    for (const auto& item : section.second) {
      const std::string path = name + "." + item.first.as<std::string>();
      const ParamEntry* entry = find_param(table, path);
      if (!entry) throw ConfigError(place(source, item.first.Mark()) + ": " + unknown_key_message(table, path));
      if (!item.second.IsScalar())
        throw ConfigError(place(source, item.second.Mark()) + ": " + path + ": expected a single value");
      const std::string text = item.second.Scalar();
      const std::string expected = set_value(*entry, text);
      if (!expected.empty())
        throw ConfigError(place(source, item.second.Mark()) + ": " + path + " = " + text + ": expected " + expected);
    }
  }
}

}  // namespace

const char* perception_mode_name(PerceptionMode mode) {
  switch (mode) {
    case PerceptionMode::kRealistic: return "realistic";
    case PerceptionMode::kNoiselessCone: return "noiseless-cone";
    case PerceptionMode::kFullState: return "full-state";
  }
  return "?";
}

void apply_sim_yaml(SimParams& p, const std::string& yaml_text, const std::string& source_name) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(place(source_name, e.mark) + ": invalid YAML: " + e.msg);
  }
  apply_node(p, root, source_name);
  try {
    validate_relations(p);
  } catch (const ConfigError& e) {
    throw ConfigError(source_name + ": " + e.what());
  }
}

SimParams parse_sim_params(const std::string& yaml_text, const std::string& source_name) {
  SimParams p;
  apply_sim_yaml(p, yaml_text, source_name);
  return p;
}

SimParams load_sim_params(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open the simulator parameter file");
  std::stringstream text;
  text << in.rdbuf();
  return parse_sim_params(text.str(), path);
}

void apply_sim_override(SimParams& p, std::string_view assignment) {
  const auto eq = assignment.find('=');
  const std::string where = "override '" + std::string(assignment) + "'";
  if (eq == std::string_view::npos) throw ConfigError(where + ": expected section.key=value");
  const std::string path(assignment.substr(0, eq));
  const std::string text(assignment.substr(eq + 1));
  auto table = param_table(p);
  const ParamEntry* entry = find_param(table, path);
  if (!entry) throw ConfigError(where + ": " + unknown_key_message(table, path));
  const std::string expected = set_value(*entry, text);
  if (!expected.empty()) throw ConfigError(where + ": " + path + " = " + text + ": expected " + expected);
  try {
    validate_relations(p);
  } catch (const ConfigError& e) {
    throw ConfigError(where + ": " + e.what());
  }
}

std::string sim_params_yaml(const SimParams& p) {
  SimParams copy = p;
  std::ostringstream out;
  out.precision(17);
  std::string section;
  for (const auto& e : param_table(copy)) {
    const auto dot = e.path.find('.');
    const std::string s = e.path.substr(0, dot);
    if (s != section) {
      section = s;
      out << s << ":\n";
    }
    out << "  " << e.path.substr(dot + 1) << ": ";
    switch (e.kind) {
      case ParamEntry::Kind::kDouble: out << *static_cast<const double*>(e.target); break;
      case ParamEntry::Kind::kInt: out << *static_cast<const int*>(e.target); break;
      case ParamEntry::Kind::kBool: out << (*static_cast<const bool*>(e.target) ? "true" : "false"); break;
      case ParamEntry::Kind::kPerceptionMode:
        out << perception_mode_name(*static_cast<const PerceptionMode*>(e.target));
        break;
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace horde::soccer
