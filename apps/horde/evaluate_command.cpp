// horde evaluate RUN_DIR: a finished (or checkpointed) soccer series' learned role policies,
// frozen (no exploration, no learning), played on held-out game seeds beside the baseline on
// the same seeds. Writes games.csv, baseline.csv and summary.json (each side's tally and the
// paired goal-difference advantage with its 95 % confidence interval) into RUN_DIR/evaluation
// (or --out), and prints them. With --agents-from DIR1,DIR2,... the agents' Hordes come from
// offline replay runs of their experience instead (offline_agents.h; RUN_DIR/evaluation_offline).
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "apps/horde/commands.h"
#include "apps/horde/json_file.h"
#include "apps/horde/offline_agents.h"
#include "apps/horde/recorded_config.h"
#include "apps/horde/series_records.h"
#include "apps/horde/statistics.h"
#include "core/horde/state_archive.h"
#include "core/rng.h"
#include "soccer/role_series.h"

namespace horde {
namespace {

constexpr std::size_t kDefaultGames = 100;
constexpr std::size_t kHeldOutFirstGame = 1000000;  // far beyond any training series

// Per game, our goal difference minus the baseline's on the same seed.
std::vector<double> paired_differences(const std::vector<soccer::GameRecord>& ours,
                                       const std::vector<soccer::GameRecord>& theirs) {
  std::vector<double> d;
  for (std::size_t k = 0; k < ours.size(); ++k) d.push_back(ours[k].difference() - theirs[k].difference());
  return d;
}

const soccer::SoccerRolesEnvironment& soccer_series(const LoadedHorde& loaded, const std::string& folder) {
  const auto* env = dynamic_cast<const soccer::SoccerRolesEnvironment*>(loaded.compiled.environment.get());
  if (!env || !env->config().learning() || !loaded.compiled.model)
    throw UsageError("evaluate: " + folder + " is not a learning soccer_roles series (environment.team: learner)");
  return *env;
}

// Sets the policy the series plays frozen (--policy NAME; default the behaviour) and returns its name.
std::string frozen_policy(const HordeModel& model, const std::string& wanted, soccer::RoleSeries& series) {
  const auto& policies = model.policies();
  if (wanted.empty()) return policies[model.behaviour()].decl.name;
  std::string known;
  for (Index p = 0; p < policies.size(); ++p) {
    if (policies[p].decl.name == wanted) {
      series.set_frozen_policy(p);
      return wanted;
    }
    known += (known.empty() ? "'" : ", '") + policies[p].decl.name + "'";
  }
  throw UsageError("evaluate: --policy " + wanted + ": the series has no such policy (known: " + known + ")");
}

// The series' learning agents as its run built them: RUPEE monitored when the run logged it
// (their checkpoints hold the monitors then).
std::unique_ptr<soccer::RoleSeries> series_agents(const soccer::SoccerRolesEnvironment& env, const LoadedHorde& loaded,
                                                  std::size_t threads) {
  const RunSettings& run = loaded.compiled.run;
  auto series = std::make_unique<soccer::RoleSeries>(env, *loaded.compiled.model, run.seed, threads);
  if (std::find(run.metrics.begin(), run.metrics.end(), "rupee") != run.metrics.end()) series->monitor_rupee();
  return series;
}

}  // namespace

int evaluate_command(const CommandLine& c) {
  const std::string& folder = c.positional[0];
  const bool offline = !c.agents_from.empty();  // the agents' Hordes from offline runs, not the series' checkpoint
  const RunRecord trained = RunRecord::open_finished(folder, !offline);
  const std::string yaml = trained.read_text("config.yaml");
  LoadedHorde loaded = load_recorded_config(trained, yaml);
  const soccer::SoccerRolesEnvironment& env = soccer_series(loaded, folder);
  const RunSettings& run = loaded.compiled.run;
  const std::unique_ptr<soccer::RoleSeries> learned = series_agents(env, loaded, c.threads.value_or(1));
  soccer::RoleSeries& series = *learned;
  const std::string policy = frozen_policy(*loaded.compiled.model, c.policy, series);
  Json agents_from;
  if (offline) {
    agents_from = load_offline_agents(series, env.config(), folder, yaml, c.agents_from);
    if (std::filesystem::exists(trained.checkpoint_file())) {  // the online agents, to compare weights with
      const std::unique_ptr<soccer::RoleSeries> online = series_agents(env, loaded, 1);
      StateReader in(trained.checkpoint_file(), hash_name(yaml));
      online->load(in);
      const std::vector<bool> same = same_weights(series, *online);
      for (std::size_t k = 0; k < same.size(); ++k) agents_from[k]["weights_equal_online"] = same[k];
    }
  } else {
    StateReader in(trained.checkpoint_file(), hash_name(yaml));
    series.load(in);  // the agents' Hordes; the series' own fields that follow are not needed
  }
  const std::size_t games = c.games.value_or(kDefaultGames);
  const std::size_t first = c.first_game.value_or(kHeldOutFirstGame);
  const std::string baseline_team = run.compare_with == "none" ? "hand_tuned" : run.compare_with;
  const std::filesystem::path default_out = trained.folder() / (offline ? "evaluation_offline" : "evaluation");
  const RunRecord out(c.out.empty() ? default_out.string() : c.out, "evaluation");
  CsvLog ours_csv(out.path("games.csv"), kGamesHeader), theirs_csv(out.path("baseline.csv"), kGamesHeader);
  std::vector<soccer::GameRecord> ours, theirs;
  for (std::size_t g = first; g < first + games; ++g) {
    ours.push_back(series.play_frozen(g));
    theirs.push_back(soccer::play_fixed_game(env.config(), baseline_team, run.seed, g));
    ours_csv.line(games_row(ours.back()));
    theirs_csv.line(games_row(theirs.back()));
  }
  ours_csv.flush();
  theirs_csv.flush();
  const SampleSummary adv = summarize(paired_differences(ours, theirs));  // mean and 95 % CI (Student's t)
  Json json = {{"trained", trained.folder().string()},
               {"first_game", first},
               {"games", games},
               {"baseline_team", baseline_team},
               {"policy", policy},
               {"agents_from", offline ? agents_from : Json("the series' checkpoint")},
               {"learned", series_json(ours, games)},
               {"baseline", series_json(theirs, games)},
               {"advantage", {{"mean_goal_difference", adv.mean}, {"ci95_low", adv.ci_low}, {"ci95_high", adv.ci_high}}}};
  out.write_text("summary.json", json_text(json));
  std::cout << "evaluation of " << folder << " (frozen, policy " << policy << "), games " << first << ".." << first + games - 1
            << ":\n";
  for (const Json& a : agents_from)
    std::cout << "  agent" << a["slot"].get<int>() << " from " << a["folder"].get<std::string>() << " (offline, replayed "
              << a["replayed"].get<std::string>() << ")"
              << (!a.contains("weights_equal_online")     ? ""
                  : a["weights_equal_online"].get<bool>() ? ": weights bit-identical to the series' checkpoint"
                                                          : ": weights differ from the series' checkpoint")
              << "\n";
  std::cout << "  learned:     " << soccer::format_series(tally(ours, 0, ours.size())) << "\n  " << baseline_team
            << ": " << soccer::format_series(tally(theirs, 0, theirs.size())) << "\n";
  char line[160];
  std::snprintf(line, sizeof line, "  advantage per game: %+.2f goals, 95 %% CI [%+.2f, %+.2f]\n", adv.mean,
                adv.ci_low, adv.ci_high);
  std::cout << line << "results: " << out.folder().string() << "\n";
  return 0;
}

}  // namespace horde
