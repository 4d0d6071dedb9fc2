#include "soccer/match_config.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "soccer/config_error.h"
#include "soccer/sim_config.h"
#include "soccer/team.h"

namespace horde::soccer {
namespace {

std::string place(const std::string& source, const YAML::Mark& mark) {
  return source + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

bool parse_integer(const std::string& text, long long lo, long long hi, long long& out) {
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && ptr == end && out >= lo && out <= hi;
}

// Sets one top-level key (or a state-variable key); returns "" or what was expected.
std::string set_key(MatchConfig& c, const std::string& key, const std::string& value) {
  long long v = 0;
  auto integer = [&](long long lo, long long hi, auto& field) -> std::string {
    if (!parse_integer(value, lo, hi, v)) return "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    field = static_cast<std::remove_reference_t<decltype(field)>>(v);
    return "";
  };
  auto team = [&](std::string& field) -> std::string {
    try {
      team_preset(value);
    } catch (const std::invalid_argument& e) {
      return std::string("a team preset (") + e.what() + ")";
    }
    field = value;
    return "";
  };
  if (key == "left") return team(c.setup.left);
  if (key == "right") return team(c.setup.right);
  if (key == "team_size") return integer(1, 11, c.setup.team_size);
  if (key == "games") return integer(1, 100000000, c.setup.games);
  if (key == "seed") return integer(0, (1ll << 62), c.setup.seed);
  if (key == "first_game") return integer(0, (1ll << 62), c.setup.first_game);
  if (key == "n_start" || key == "state_variables.n_start") return integer(1, 11, c.variables.n_start);
  if (key == "n_end" || key == "state_variables.n_end") return integer(1, 11, c.variables.n_end);
  if (key == "m_max" || key == "state_variables.m_max") return integer(0, 11, c.variables.m_max);
  return "?";
}

constexpr const char* kKnownKeys = "sim, sim_overrides, left, right, team_size, games, seed, first_game, state_variables";

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void check_variables(const MatchConfig& c, const std::string& where) {
  try {
    validate_state_variables(c.variables, c.setup.team_size);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(where + ": " + e.what());
  }
}

}  // namespace

MatchConfig parse_match_config(const std::string& yaml_text, const std::string& source, const std::string& base_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(place(source, e.mark) + ": invalid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw ConfigError(source + ": expected a mapping");
  MatchConfig c;
  if (root["sim"]) {
    const YAML::Node s = root["sim"];
    if (!s.IsScalar()) throw ConfigError(place(source, s.Mark()) + ": sim: expected a file name");
    std::string path = s.Scalar();
    if (!std::filesystem::exists(path) && !base_dir.empty() && std::filesystem::exists(base_dir + "/" + path))
      path = base_dir + "/" + path;
    if (!std::filesystem::exists(path)) throw ConfigError(place(source, s.Mark()) + ": sim: cannot find " + s.Scalar());
    c.sim_path = path;
    c.sim = load_sim_params(path);
  }
  for (const auto& item : root) {
    const std::string key = item.first.as<std::string>();
    const YAML::Mark at = item.first.Mark();
    if (key == "sim") continue;
    if (key == "sim_overrides") {
      if (!item.second.IsMap()) throw ConfigError(place(source, item.second.Mark()) + ": sim_overrides: expected a mapping");
      for (const auto& o : item.second) {
        try {
          apply_sim_override(c.sim, o.first.as<std::string>() + "=" + o.second.as<std::string>());
        } catch (const ConfigError& e) {
          throw ConfigError(place(source, o.first.Mark()) + ": " + e.what());
        }
      }
      continue;
    }
    if (key == "state_variables") {
      if (!item.second.IsMap()) throw ConfigError(place(source, item.second.Mark()) + ": state_variables: expected a mapping");
      for (const auto& v : item.second) {
        const std::string sub = "state_variables." + v.first.as<std::string>();
        const std::string expected = v.second.IsScalar() ? set_key(c, sub, v.second.Scalar()) : "a single value";
        if (expected == "?")
          throw ConfigError(place(source, v.first.Mark()) + ": unknown key '" + sub + "' (expected n_start, n_end, m_max)");
        if (!expected.empty())
          throw ConfigError(place(source, v.second.Mark()) + ": " + sub + " = " + v.second.Scalar() + ": expected " + expected);
      }
      continue;
    }
    if (!item.second.IsScalar()) throw ConfigError(place(source, item.second.Mark()) + ": " + key + ": expected a single value");
    const std::string expected = set_key(c, key, item.second.Scalar());
    if (expected == "?") throw ConfigError(place(source, at) + ": unknown key '" + key + "' (expected one of " + kKnownKeys + ")");
    if (!expected.empty())
      throw ConfigError(place(source, item.second.Mark()) + ": " + key + " = " + item.second.Scalar() + ": expected " + expected);
  }
  check_variables(c, source);
  return c;
}

MatchConfig load_match_config(const std::string& path) {
  return parse_match_config(read_file(path), path, std::filesystem::path(path).parent_path().string());
}

void apply_match_override(MatchConfig& c, std::string_view assignment) {
  const auto eq = assignment.find('=');
  const std::string where = "override '" + std::string(assignment) + "'";
  if (eq == std::string_view::npos) throw ConfigError(where + ": expected key=value");
  const std::string key(assignment.substr(0, eq));
  const std::string value(assignment.substr(eq + 1));
  if (key.rfind("sim.", 0) == 0) {
    apply_sim_override(c.sim, key.substr(4) + "=" + value);
    return;
  }
  if (key == "sim") {
    c.sim_path = value;
    c.sim = load_sim_params(value);
    return;
  }
  const std::string expected = set_key(c, key, value);
  if (expected == "?")
    throw ConfigError(where + ": unknown key '" + key +
                      "' (expected games, seed, first_game, left, right, team_size, n_start, n_end, m_max, sim, sim.<section>.<key>)");
  if (!expected.empty()) throw ConfigError(where + ": " + key + " = " + value + ": expected " + expected);
}

}  // namespace horde::soccer
