#include "apps/horde/offline_agents.h"

#include <cstring>
#include <filesystem>
#include <sstream>

#include "apps/horde/command_line.h"
#include "apps/horde/run_record.h"
#include "core/horde/state_archive.h"
#include "core/rng.h"

namespace horde {
namespace {

namespace fs = std::filesystem;

// A top-level section of a canonical config.yaml: its key and its lines (the key's line first).
struct Section {
  std::string key;
  std::vector<std::string> lines;
};

std::vector<Section> sections(const std::string& yaml) {
  std::vector<Section> out;
  std::istringstream in(yaml);
  for (std::string line; std::getline(in, line);) {
    const bool top = !line.empty() && line[0] != ' ' && line[0] != '-' && line[0] != '#';
    if (top) out.push_back({line.substr(0, line.find(':')), {}});
    if (!out.empty()) out.back().lines.push_back(line);
  }
  return out;
}

// Every section but environment and run: what the compiled model is made of.
std::vector<std::string> model_lines(const std::string& yaml) {
  std::vector<std::string> lines;
  for (const Section& s : sections(yaml))
    if (s.key != "environment" && s.key != "run") lines.insert(lines.end(), s.lines.begin(), s.lines.end());
  return lines;
}

// The value of `key` in a section's first level (`  key: value`), "" when it has none.
std::string section_value(const std::string& yaml, const std::string& section, const std::string& key) {
  for (const Section& s : sections(yaml))
    if (s.key == section)
      for (const std::string& line : s.lines)
        if (line.rfind("  " + key + ": ", 0) == 0) return line.substr(key.size() + 4);
  return "";
}

std::string trimmed(const std::string& line) {
  const auto first = line.find_first_not_of(' ');
  return first == std::string::npos ? "" : line.substr(first);
}

// Where two models differ ("" when they are the same): the first differing line of the
// config without environment and run, with its top-level section.
std::string model_difference(const std::string& series_yaml, const std::string& offline_yaml) {
  const std::vector<std::string> a = model_lines(series_yaml), b = model_lines(offline_yaml);
  std::string section;
  for (std::size_t k = 0; k < std::max(a.size(), b.size()); ++k) {
    const std::string x = k < a.size() ? a[k] : "(end)", y = k < b.size() ? b[k] : "(end)";
    if (!x.empty() && x[0] != ' ' && x[0] != '-') section = x.substr(0, x.find(':'));
    if (x != y)
      return "in its " + section + " section, '" + trimmed(y) + "' where the series has '" + trimmed(x) + "'";
  }
  return "";
}

// The first Lua copy that the model's functions name (`file: lua/F.lua`) and that differs
// between the two run folders ("" when none does).
std::string lua_difference(const RunRecord& series, const RunRecord& offline, const std::string& yaml) {
  const std::string named = "file: lua/";
  for (const std::string& line : model_lines(yaml))
    if (const auto at = line.find(named); at != std::string::npos) {
      const std::string file = line.substr(at + named.size() - 4);
      if (series.read_text(file) != offline.read_text(file))
        return "its " + file + " differs from the series' (the model's Lua functions)";
    }
  return "";
}

// When the offline run replayed the series' own experience of agent `slot` but stopped before
// its end (run.steps reached), what it missed; "" otherwise (or when the series' summary.json,
// written when it ends, does not say how many decisions the agent took).
std::string unfinished_replay(const RunRecord& series, int slot, const std::string& yaml, std::uint64_t steps) {
  const fs::path own = series.path("experience_agent" + std::to_string(slot) + ".hxp");
  std::error_code ec;
  if (!fs::equivalent(section_value(yaml, "environment", "file"), own, ec) || ec || !fs::exists(series.path("summary.json")))
    return "";
  std::uint64_t decisions = 0;
  try {
    const Json summary = read_json_file(series.path("summary.json"));
    for (const Json& agent : summary.at("agents"))
      if (agent.at("slot").get<int>() == slot) decisions = agent.at("decisions").get<std::uint64_t>();
  } catch (const std::exception&) {
    return "";  // not a summary that says (the model check and the checkpoint's own checks remain)
  }
  if (decisions == 0 || decisions == steps) return "";
  return "its replay of " + own.string() + " stopped after " + std::to_string(steps) + " of the agent's " +
         std::to_string(decisions) + " decisions (run.steps ended it)";
}

[[noreturn]] void refuse(const std::string& folder, const std::string& what) {
  throw UsageError("evaluate --agents-from: " + folder + ": " + what);
}

// Checks that `folder` is a finished replay run of the series' model; returns its config.yaml.
std::string check_offline_run(const std::string& folder, int slot, const RunRecord& series,
                              const std::string& series_yaml) {
  const fs::path& series_folder = series.folder();
  const std::string relearn = "relearn it with scripts/offline_relearn.sh " + series_folder.string() + ", or horde run " +
                              (series_folder / "config.yaml").string() + " '~environment' '+environment={type: replay, "
                              "file: " + (series_folder / ("experience_agent" + std::to_string(slot) + ".hxp")).string() +
                              "}' run.steps=1000000000 run.checkpoint_every=1000000000";
  if (!fs::is_directory(folder)) refuse(folder, "no such run folder");
  const RunRecord record = RunRecord::open_finished(folder, false);
  RunStatus status;
  try {
    status = record.read_status();
  } catch (const std::exception& e) {
    refuse(folder, e.what());
  }
  const std::string yaml = record.read_text("config.yaml");
  if (status.status.empty() || yaml.empty()) refuse(folder, "not a run folder (no status.json or config.yaml)");
  const std::string type = section_value(yaml, "environment", "type");
  if (type != "replay")
    refuse(folder, "not an offline replay run (its environment is '" + type + "', not replay); " + relearn);
  if (status.status != "done")
    refuse(folder, "not a finished replay run (status " + status.status +
                       (status.reason.empty() ? "" : ": " + status.reason) + "); " + relearn);
  if (!fs::exists(record.checkpoint_file()) ||
      status.checkpoint_step != static_cast<std::int64_t>(status.steps))
    refuse(folder, "its final state was not checkpointed (" +
                       (status.checkpoint_step < 0 ? std::string("no checkpoint")
                                                   : "last checkpoint at step " + std::to_string(status.checkpoint_step)) +
                       ", the run ended at step " + std::to_string(status.steps) + "; a run keeps its final state with "
                       "run.checkpoint_every > 0); " + relearn);
  if (const std::string d = unfinished_replay(series, slot, yaml, status.steps); !d.empty()) refuse(folder, d + "; " + relearn);
  if (const std::string d = model_difference(series_yaml, yaml); !d.empty())
    refuse(folder, "its model differs from the series' (the demons, features, policies and signals, i.e. config.yaml "
                   "without its environment and run sections, must be the series'): " + d + "; " + relearn);
  if (const std::string d = lua_difference(series, record, yaml); !d.empty()) refuse(folder, d + "; " + relearn);
  return yaml;
}

}  // namespace

Json load_offline_agents(soccer::RoleSeries& series, const soccer::RoleSeriesConfig& config,
                         const std::string& series_folder, const std::string& series_yaml,
                         const std::vector<std::string>& folders) {
  if (config.parameter_sharing)
    throw UsageError("evaluate --agents-from: " + series_folder + " shares one set of weights among its agents "
                     "(environment.parameter_sharing: true); a replay relearns one agent's stream without its "
                     "teammates' updates, so there is no offline counterpart of the series' agents");
  if (folders.size() != series.agents())
    throw UsageError("evaluate --agents-from: " + std::to_string(folders.size()) + " folder" +
                     (folders.size() == 1 ? "" : "s") + " for the " + std::to_string(series.agents()) +
                     " learning agents of " + series_folder + " (expected one offline run per agent, slots 1.." +
                     std::to_string(series.agents()) + " in order)");
  const RunRecord series_record = RunRecord::open_finished(series_folder, false);
  Json agents = Json::array();
  for (std::size_t k = 0; k < folders.size(); ++k) {
    const std::string& folder = folders[k];
    const std::string yaml = check_offline_run(folder, series.slot(k), series_record, series_yaml);
    try {
      StateReader in(RunRecord::open_finished(folder, false).checkpoint_file(), hash_name(yaml));
      series.load_agent(k, in);
    } catch (const CheckpointError& e) {
      refuse(folder, std::string("its checkpoint does not load into agent ") + std::to_string(series.slot(k)) + ": " +
                         e.what());
    }
    agents.push_back({{"slot", series.slot(k)}, {"folder", folder}, {"replayed", section_value(yaml, "environment", "file")}});
  }
  return agents;
}

std::vector<bool> same_weights(const soccer::RoleSeries& series, const soccer::RoleSeries& other) {
  std::vector<bool> same;
  std::vector<Real> a, b;
  for (std::size_t k = 0; k < series.agents(); ++k) {
    const Horde &x = series.horde(k), &y = other.horde(k);
    bool equal = x.model().demons().size() == y.model().demons().size();
    for (Index d = 0; equal && d < x.model().demons().size(); ++d) {
      a.resize(x.weight_size(d));
      b.resize(y.weight_size(d));
      if (a.size() != b.size()) equal = false;
      if (!equal) break;
      x.copy_weights(d, a);
      y.copy_weights(d, b);
      equal = std::memcmp(a.data(), b.data(), a.size() * sizeof(Real)) == 0;
    }
    same.push_back(equal);
  }
  return same;
}

}  // namespace horde
