#include "apps/horde/series_run.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "apps/horde/console_log.h"
#include "apps/horde/interrupt.h"
#include "apps/horde/plots.h"
#include "apps/horde/recorded_config.h"
#include "apps/horde/run_files.h"
#include "apps/horde/run_outcome.h"
#include "apps/horde/series_records.h"
#include "core/horde/experience_log.h"
#include "core/horde/state_archive.h"
#include "core/rng.h"
#include "dsl/canonical_yaml.h"
#include "soccer/role_series.h"
#include "soccer/sim_config.h"

namespace horde {
namespace {

using soccer::GameRecord;

// One line per game on a terminal (redrawn), every tenth of the series otherwise.
class SeriesProgress {
 public:
  SeriesProgress(std::uint64_t games, bool enabled)
      : games_(games), enabled_(enabled), terminal_(isatty(STDERR_FILENO) != 0),
        start_(std::chrono::steady_clock::now()) {}
  void update(const std::vector<GameRecord>& played, std::uint64_t done) {
    if (!enabled_ || (!terminal_ && done % std::max<std::uint64_t>(1, games_ / 10) != 0 && done != games_)) return;
    const Tally t = tally(played, 0, played.size());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double eta = played.empty() ? 0 : seconds / static_cast<double>(played.size()) * static_cast<double>(games_ - done);
    char buf[200];
    std::snprintf(buf, sizeof buf, "game %llu/%llu  W/D/L %d/%d/%d  goal difference %+.2f  %.0f s, ETA %.0f s",
                  static_cast<unsigned long long>(done), static_cast<unsigned long long>(games_), t.wins, t.draws,
                  t.losses, t.mean_difference, seconds, eta);
    last_ = buf;
    if (terminal_) {  // redrawn in place, past std::cerr, so that console.log gets only the final line
      std::fprintf(stderr, "\r%s\033[K", buf);
      std::fflush(stderr);
    } else {
      std::cerr << buf << std::endl;
    }
  }
  void finish() {
    if (!enabled_ || !terminal_) return;
    std::fprintf(stderr, "\n");
    ConsoleLog::note(last_);
  }

 private:
  std::uint64_t games_;
  bool enabled_, terminal_;
  std::string last_;  // the line drawn last
  std::chrono::steady_clock::time_point start_;
};

// What a series run works with; fresh and resumed runs share it.
struct SeriesSession {
  const CommandLine& command;
  RunRecord record;
  LoadedHorde& loaded;
  RunSettings run;
  const soccer::SoccerRolesEnvironment& env;
  std::uint64_t config_hash = 0;
  std::unique_ptr<soccer::RoleSeries> series;  // null for a fixed strategy
  std::vector<std::unique_ptr<ExperienceWriter>> experience;  // per agent, with run.record.trajectory
  std::vector<GameRecord> games, baseline;     // played so far
  std::vector<double> peak_rupee;              // per agent demon, the largest RUPEE at a game's end
  double seconds = 0;                          // learning time before this process (resumed runs)
  std::int64_t checkpoint_game = -1;           // games done at the last checkpoint
  std::vector<std::uint64_t> experience_bytes, experience_records;  // per agent, at the last checkpoint
};

// A prediction counts as learned once its RUPEE (White 2015 §8.4.2, a measure of learning
// progress) has fallen below a quarter of its peak at a game's end; a convention: the
// summary keeps rupee and peak_rupee for other readings.
bool learned_by_rupee(Real rupee, double peak) { return peak > 0 && static_cast<double>(rupee) < 0.25 * peak; }

void write_metrics(SeriesSession& s, MetricsWriter& metrics) {
  if (!s.series) return;
  const auto& wanted = s.run.metrics;
  const std::size_t demons = s.series->horde(0).model().demons().size();
  for (std::size_t a = 0; a < s.series->agents(); ++a) {
    const Horde& h = s.series->horde(a);
    metrics.demon_rows(h, wanted, "agent" + std::to_string(s.series->slot(a)) + ".");
    for (std::size_t d = 0; d < demons; ++d) {
      const DemonReport& r = h.report(static_cast<Index>(d));
      if (h.monitors_rupee()) {
        double& peak = s.peak_rupee[a * demons + d];
        peak = std::max(peak, static_cast<double>(r.rupee));
      }
    }
  }
}

void write_summary(const SeriesSession& s, const std::string& status) {
  const soccer::RoleSeriesConfig& c = s.env.config();
  Json json = {{"status", status}, {"team", c.team}, {"team_size", c.team_size}, {"opponents", c.opponents},
               {"seconds", s.seconds}, {"bin_games", s.run.bin_games}, {"series", series_json(s.games, s.run.bin_games)}};
  if (!s.baseline.empty()) {
    json["baseline_team"] = s.run.compare_with;
    json["baseline"] = series_json(s.baseline, s.run.bin_games);
  }
  if (s.series) {
    const std::size_t demons = s.series->horde(0).model().demons().size();
    json["learning_agents"] = s.series->agents();
    json["demons_per_agent"] = demons;
    Json agents = Json::array();
    for (std::size_t a = 0; a < s.series->agents(); ++a) {
      const Horde& h = s.series->horde(a);
      Json agent = {{"slot", s.series->slot(a)}, {"decisions", h.steps()}, {"episodes", h.episodes()}};
      Json rows = Json::array();
      std::uint64_t learned = 0;
      for (std::size_t d = 0; d < demons; ++d) {
        const DemonReport& r = h.report(static_cast<Index>(d));
        Json row = {{"name", h.model().demons()[d].decl.name},
                    {"prediction", static_cast<double>(r.prediction)},
                    {"td_error", static_cast<double>(r.delta)},
                    {"ude", static_cast<double>(r.ude)}};
        if (h.monitors_rupee()) {
          const double peak = s.peak_rupee[a * demons + d];
          const bool done = learned_by_rupee(r.rupee, peak);
          learned += done ? 1 : 0;
          row["rupee"] = static_cast<double>(r.rupee);
          row["peak_rupee"] = peak;
          row["learned"] = done;
        }
        rows.push_back(std::move(row));
      }
      agent["demons"] = std::move(rows);
      if (h.monitors_rupee()) agent["demons_learned"] = learned;
      agents.push_back(std::move(agent));
    }
    json["agents"] = std::move(agents);
  }
  s.record.write_text("summary.json", json_text(json));
}

// checkpoint/state.bin: every agent's Horde, then the games played and the files' offsets.
template <class Archive, class Bytes>
void series_fields(Archive& a, SeriesSession& s, Bytes& games_bytes, Bytes& baseline_bytes, Bytes& metrics_bytes) {
  a.section("series");
  std::uint64_t played = s.games.size();
  a.io(played);
  a.io(s.seconds);
  a.io(s.peak_rupee);
  a.io(games_bytes);
  a.io(baseline_bytes);
  a.io(metrics_bytes);
  std::uint64_t recorders = s.experience.size();
  a.io(recorders);
  s.experience_bytes.resize(recorders);
  s.experience_records.resize(recorders);
  for (std::size_t k = 0; k < recorders; ++k) {
    if (k < s.experience.size() && s.experience[k]) {  // writing: where each recording stands
      s.experience_bytes[k] = s.experience[k]->bytes();
      s.experience_records[k] = s.experience[k]->records();
    }
    a.io(s.experience_bytes[k]);
    a.io(s.experience_records[k]);
  }
  s.games.resize(played);
  s.baseline.resize(s.run.compare_with == "none" ? 0 : played);
}

// Per agent: how many of its demons have been learned by the RUPEE criterion of the summary.
void print_learned(const SeriesSession& s) {
  const std::size_t demons = s.series->horde(0).model().demons().size();
  std::cout << "  learned (RUPEE below a quarter of its peak):";
  for (std::size_t a = 0; a < s.series->agents(); ++a) {
    std::size_t learned = 0;
    for (std::size_t d = 0; d < demons; ++d) {
      learned += learned_by_rupee(s.series->horde(a).report(static_cast<Index>(d)).rupee, s.peak_rupee[a * demons + d]);
    }
    std::cout << (a ? "," : "") << " agent" << s.series->slot(a) << " " << learned << " of " << demons;
  }
  std::cout << " demons\n";
}

// run.plot: learning_curve.png in the folder; a failure to draw is a warning (the results stand).
void plot_learning_curve(const SeriesSession& s) {
  PlotRequest r;
  r.runs = {s.record.folder()};
  r.out = s.record.path("learning_curve.png");
  r.bin_games = s.run.bin_games;
  try {
    plot_runs(r);
    std::cout << "plot: " << r.out.string() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "horde: warning: no learning curve: " << e.what() << "\n";
  }
}

int play_series(SeriesSession& s, std::int64_t games_bytes, std::int64_t baseline_bytes, std::int64_t metrics_bytes) {
  const soccer::RoleSeriesConfig& c = s.env.config();
  const bool resumed = games_bytes >= 0;
  // A resumed series cuts its tables back to the checkpoint's offsets (a negative offset: new).
  auto table = [&](const char* name, std::int64_t keep) {
    return keep >= 0 ? std::make_unique<CsvLog>(s.record.path(name), static_cast<std::uint64_t>(keep))
                     : std::make_unique<CsvLog>(s.record.path(name), kGamesHeader);
  };
  std::unique_ptr<CsvLog> games = table("games.csv", games_bytes), baseline;
  if (s.run.compare_with != "none") baseline = table("baseline.csv", baseline_bytes);
  std::unique_ptr<MetricsWriter> metrics;
  if (s.series)
    metrics = resumed ? std::make_unique<MetricsWriter>(s.record.path("metrics.csv"), static_cast<std::uint64_t>(metrics_bytes))
                      : std::make_unique<MetricsWriter>(s.record.path("metrics.csv"));
  SeriesProgress progress(static_cast<std::uint64_t>(c.games), !s.command.quiet);
  InterruptGuard guard;
  std::string status = "done", reason;
  const double before = s.seconds;
  const auto start = std::chrono::steady_clock::now();
  auto heartbeat = start;  // status.json last written
  auto elapsed = [&] { return before + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  auto checkpoint = [&] {
    std::filesystem::create_directories(s.record.checkpoint_file().parent_path());
    s.seconds = elapsed();
    std::uint64_t gb = games->bytes(), bb = baseline ? baseline->bytes() : 0, mb = metrics ? metrics->bytes() : 0;
    StateWriter out(s.record.checkpoint_file(), s.config_hash);
    s.series->save(out);
    series_fields(out, s, gb, bb, mb);
    out.commit();
    s.checkpoint_game = static_cast<std::int64_t>(s.games.size());
    s.record.set_status("running", "", s.games.size(), s.checkpoint_game);
  };
  try {
    for (std::uint64_t g = s.games.size(); g < static_cast<std::uint64_t>(c.games); ++g) {
      if (interrupted) {
        status = "interrupted";
        reason = "interrupted (SIGINT/SIGTERM) after game " + std::to_string(g);
        if (s.series && s.run.checkpoint_every > 0) {
          if (static_cast<std::int64_t>(g) != s.checkpoint_game) checkpoint();
          reason += "; resume with: horde run --resume " + s.record.folder().string();
        }
        break;
      }
      const GameRecord played = s.series ? s.series->play(g) : soccer::play_fixed_game(c, c.team, s.run.seed, g);
      s.games.push_back(played);
      games->line(games_row(played));
      if (baseline) {
        s.baseline.push_back(soccer::play_fixed_game(c, s.run.compare_with, s.run.seed, g));
        baseline->line(games_row(s.baseline.back()));
      }
      if (metrics && (g + 1) % s.run.log_interval == 0) write_metrics(s, *metrics);
      if (s.series && s.run.checkpoint_every > 0 && (g + 1) % s.run.checkpoint_every == 0) checkpoint();
      progress.update(s.games, g + 1);
      if (std::chrono::duration<double>(std::chrono::steady_clock::now() - heartbeat).count() >= s.run.heartbeat_seconds) {
        heartbeat = std::chrono::steady_clock::now();
        s.record.set_status("running", "", s.games.size(), s.checkpoint_game,
                            metrics ? static_cast<std::int64_t>(metrics->bytes()) : -1);
      }
    }
  } catch (const std::exception& e) {
    // SIGINT while Lua ran stops that Lua with an error: interrupted, not broken (the game
    // was left half played: no checkpoint now; --resume starts from the last one).
    status = interrupted ? "interrupted" : "failed";
    reason = interrupted ? "interrupted (SIGINT/SIGTERM) during game " + std::to_string(s.games.size()) : e.what();
  }
  progress.finish();
  auto attempt = [&](auto&& write) { attempt_write(status, reason, write); };

  // The learned weights stay with a finished series (for `horde evaluate`, and to extend it)
  // when it checkpoints; the checkpoint comes before the last games' metrics rows, which an
  // extension drops (a longer series has no row there).
  if (status == "done" && s.series && s.run.checkpoint_every > 0 &&
      s.checkpoint_game != static_cast<std::int64_t>(s.games.size()))
    attempt(checkpoint);
  attempt([&] {
    if (status == "done" && metrics && !s.games.empty() && s.games.size() % s.run.log_interval != 0)
      write_metrics(s, *metrics);
    s.seconds = elapsed();
    games->flush();
    if (baseline) baseline->flush();
    if (metrics) metrics->flush();
    for (auto& e : s.experience) e->flush();
  });
  attempt([&] { finish_meta(s.record, status); });
  attempt([&] { write_summary(s, status); });
  record_final_status(s.record, status, reason, s.games.size(), s.checkpoint_game);
  const Tally all = tally(s.games, 0, s.games.size());
  std::cout << "series " << status << ": " << c.team << " against ";
  for (std::size_t k = 0; k < c.opponents.size(); ++k) std::cout << (k ? "/" : "") << c.opponents[k];
  std::cout << ", " << c.team_size << "v" << c.team_size << ", " << s.seconds << " s\n";
  std::cout << "  " << c.team << ":  " << soccer::format_series(all) << "\n";
  const std::size_t bin = s.run.bin_games, n = s.games.size();
  if (n > bin) std::cout << "  last " << bin << " games: " << soccer::format_series(tally(s.games, n - bin, n)) << "\n";
  if (!s.baseline.empty()) {
    std::cout << "  " << s.run.compare_with << " on the same game seeds: "
              << soccer::format_series(tally(s.baseline, 0, s.baseline.size())) << "\n";
    if (n > bin)
      std::cout << "  " << s.run.compare_with << ", last " << bin << " games: "
                << soccer::format_series(tally(s.baseline, n - bin, n)) << "\n";
  }
  if (s.series && s.series->horde(0).monitors_rupee()) print_learned(s);
  if (status != "done") std::cerr << "horde: run " << status << ": " << reason << "\n";
  std::cout << "results: " << s.record.folder().string() << "\n";
  if (s.run.plot && !s.games.empty()) plot_learning_curve(s);
  if (status == "interrupted") return kInterruptedExit;
  return status == "done" ? 0 : 1;
}

std::string experience_file(const SeriesSession& s, std::size_t agent) {
  return s.record.path("experience_agent" + std::to_string(s.series->slot(agent)) + ".hxp").string();
}

// One recording per learning agent (run.record.trajectory), fed as its Horde learns; a resumed
// run reopens them cut back to the checkpoint.
void open_recordings(SeriesSession& s, bool resumed) {
  if (!s.series || !s.run.record_trajectory) return;
  for (std::size_t k = 0; k < s.series->agents(); ++k) {
    const std::string file = experience_file(s, k);
    s.experience.push_back(resumed ? std::make_unique<ExperienceWriter>(file, s.env.signals(), s.experience_bytes.at(k),
                                                                        s.experience_records.at(k))
                                   : std::make_unique<ExperienceWriter>(file, s.env.signals(), s.env.num_actions()));
  }
  s.series->set_learned_observer([&s](std::size_t agent, const Horde& h) { s.experience[agent]->record(h); });
}

// Refuses what a series cannot play; "" when fine.
std::string series_problem(const LoadedHorde& loaded, const soccer::RoleSeriesConfig& c) {
  if (c.learning() && loaded.compiled.no_demons) return "environment.team: learner needs demons (a role demon at least)";
  if (!c.learning() && !loaded.compiled.no_demons)
    return "environment.team: '" + c.team + "' is a fixed strategy and plays without demons; remove the demons or set team: learner";
  return "";
}

std::unique_ptr<soccer::RoleSeries> make_series(const LoadedHorde& loaded, const RunSettings& run,
                                                const soccer::SoccerRolesEnvironment& env) {
  if (!env.config().learning()) return nullptr;
  auto series = std::make_unique<soccer::RoleSeries>(env, *loaded.compiled.model, run.seed, run.threads);
  if (std::find(run.metrics.begin(), run.metrics.end(), "rupee") != run.metrics.end()) series->monitor_rupee();
  return series;
}

}  // namespace

int run_role_series(const CommandLine& c, LoadedHorde& loaded, const RunSettings& run,
                    const soccer::SoccerRolesEnvironment& env) {
  if (const std::string problem = series_problem(loaded, env.config()); !problem.empty()) {
    std::cerr << c.positional[0] << ": error: " << problem << "\n";
    return 2;
  }
  const std::string yaml = recorded_yaml(loaded.config.spec);
  SeriesSession s{c, RunRecord(c.out, config_name(c.positional[0]), run.runs_folder), loaded, run, env, hash_name(yaml), {}, {}, {}, {}, {}, 0, -1, {}, {}};
  write_run_inputs(s.record, c, loaded, yaml, run);
  const ConsoleLog console(s.record.path("console.log"));
  s.record.write_text("sim.yaml", soccer::sim_params_yaml(env.config().sim));
  s.series = make_series(loaded, run, env);
  if (s.series) s.peak_rupee.assign(s.series->agents() * s.series->horde(0).model().demons().size(), 0);
  open_recordings(s, false);
  return play_series(s, -1, -1, -1);
}

int resume_role_series(const CommandLine& c, RunRecord record, ResumedConfig& config,
                       const soccer::SoccerRolesEnvironment& env) {
  RunSettings run = config.loaded.compiled.run;
  if (c.threads) run.threads = *c.threads;
  SeriesSession s{c, std::move(record), config.loaded, run, env, config.checkpoint_hash, {}, {}, {}, {}, {}, 0, -1, {}, {}};
  s.series = make_series(config.loaded, run, env);
  if (!s.series) throw std::runtime_error("a fixed-strategy series keeps no checkpoint; run it again");
  s.peak_rupee.assign(s.series->agents() * s.series->horde(0).model().demons().size(), 0);
  // Everything is read and checked before the folder is touched.
  StateReader in(s.record.checkpoint_file(), s.config_hash);
  s.series->load(in);
  std::uint64_t games_bytes = 0, baseline_bytes = 0, metrics_bytes = 0;
  series_fields(in, s, games_bytes, baseline_bytes, metrics_bytes);  // reads the count into s.games' size
  const std::uint64_t played = s.games.size();
  in.finish();
  if (!config.extension.empty() && s.record.status() == "done" && static_cast<std::uint64_t>(env.config().games) <= played)
    throw UsageError(s.record.folder().string() + ": the series is done after " + std::to_string(played) +
                     " games; to extend it, give a larger environment.games");
  record_extension(s.record, config);
  s.config_hash = hash_name(config.yaml);  // the checkpoints from here on carry the config it goes on with
  const ConsoleLog console(s.record.path("console.log"));
  std::vector<std::pair<std::filesystem::path, std::uint64_t>> offsets = {
      {s.record.path("games.csv"), games_bytes}, {s.record.path("baseline.csv"), baseline_bytes},
      {s.record.path("metrics.csv"), metrics_bytes}};
  for (std::size_t k = 0; k < s.experience_bytes.size(); ++k)
    offsets.emplace_back(experience_file(s, k), s.experience_bytes[k]);
  if (const std::string dropped = dropped_after_checkpoint(offsets, "game " + std::to_string(played)); !dropped.empty())
    std::cerr << dropped << "\n";
  open_recordings(s, true);
  s.games = read_games(s.record.path("games.csv"), played);
  if (s.run.compare_with != "none") s.baseline = read_games(s.record.path("baseline.csv"), played);
  s.checkpoint_game = static_cast<std::int64_t>(played);
  const std::string what = config.extension.empty() ? "resumed" : "extended";
  s.record.set_status("running", what + " after game " + std::to_string(played), played, s.checkpoint_game);
  if (!c.quiet) std::cerr << (config.extension.empty() ? "resuming " : "extending ") << s.record.folder().string()
                          << " after game " << played << "\n";
  return play_series(s, static_cast<std::int64_t>(games_bytes), static_cast<std::int64_t>(baseline_bytes),
                     static_cast<std::int64_t>(metrics_bytes));
}

}  // namespace horde
