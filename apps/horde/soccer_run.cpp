// `horde run` on a soccer match file (configs/soccer/match_*.yaml): plays the series between
// the two teams and keeps a run record like any other run (config copy, overrides, meta,
// summary with W/D/L and goal difference, status).
#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>

#include "apps/horde/build_info.h"
#include "apps/horde/json_writer.h"
#include "apps/horde/run_record.h"
#include "apps/horde/soccer_run.h"
#include "soccer/config_error.h"
#include "soccer/match.h"
#include "soccer/match_config.h"

namespace horde {

bool is_soccer_match_file(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  bool left = false, right = false, demons = false;
  while (std::getline(in, line)) {
    left = left || line.rfind("left:", 0) == 0;
    right = right || line.rfind("right:", 0) == 0;
    demons = demons || line.rfind("demons:", 0) == 0;
  }
  return left && right && !demons;
}

int run_soccer_match(const CommandLine& c) {
  const std::string& path = c.positional[0];
  soccer::MatchConfig config;
  try {
    config = soccer::load_match_config(path);
    for (const auto& o : c.overrides) soccer::apply_match_override(config, o);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    RunRecord record(c.out, std::filesystem::path(path).stem().string());
    record.write_text("errors.txt", std::string(e.what()) + "\n");
    return 2;
  }
  RunRecord record(c.out, std::filesystem::path(path).stem().string());
  record.set_status("running", "", 0);
  record.copy_in(path, "config/" + std::filesystem::path(path).filename().string());
  std::string overrides;
  for (const auto& o : c.overrides) overrides += o + "\n";
  record.write_text("overrides.txt", overrides);
  const soccer::MatchSetup& s = config.setup;
  {
    std::ostringstream meta;
    JsonWriter json(meta);
    json.begin_object()
        .field("config", path)
        .field("git_commit", build_commit())
        .field("git_dirty", build_dirty())
        .field("seed", s.seed)
        .field("compiler", build_compiler())
        .field("build_type", build_type())
        .end_object();
    record.write_text("meta.json", meta.str());
  }
  const auto start = std::chrono::steady_clock::now();
  const soccer::SeriesResult r = soccer::play_series(config.sim, s);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ostringstream summary;
  JsonWriter json(summary);
  json.begin_object()
      .field("left", s.left)
      .field("right", s.right)
      .field("team_size", s.team_size)
      .field("games", r.games())
      .field("wins", r.wins)
      .field("draws", r.draws)
      .field("losses", r.losses)
      .field("mean_goal_difference", r.mean_difference)
      .field("sd_goal_difference", r.sd_difference)
      .field("mean_goals_for", r.mean_for)
      .field("mean_goals_against", r.mean_against)
      .field("seconds", seconds);
  json.key("goal_differences").begin_array();
  for (int d : r.differences) json.value(d);
  json.end_array().end_object();
  record.write_text("summary.json", summary.str());
  record.set_status("done", "", static_cast<std::uint64_t>(r.games()));
  std::cout << s.left << " vs " << s.right << ", " << s.team_size << "v" << s.team_size << ": "
            << soccer::format_series(r) << "\n";
  std::cout << "results: " << record.folder().string() << "\n";
  return 0;
}

}  // namespace horde
