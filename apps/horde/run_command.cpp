// horde run: load, compile, learn, and keep a record of the run.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "apps/horde/build_info.h"
#include "apps/horde/commands.h"
#include "apps/horde/console_log.h"
#include "apps/horde/csv_log.h"
#include "apps/horde/episode_log.h"
#include "apps/horde/interval_means.h"
#include "apps/horde/json_file.h"
#include "apps/horde/load_horde.h"
#include "apps/horde/multirun.h"
#include "apps/horde/progress.h"
#include "apps/horde/recorded_config.h"
#include "apps/horde/run_record.h"
#include "apps/horde/interrupt.h"
#include "apps/horde/run_files.h"
#include "apps/horde/run_outcome.h"
#include "apps/horde/series_run.h"
#include "apps/horde/value_error.h"
#include "core/horde/experience_log.h"
#include "core/horde/horde.h"
#include "core/horde/state_archive.h"
#include "core/rng.h"
#include "dsl/canonical_yaml.h"
#include "soccer/soccer_roles.h"

namespace horde {
namespace {

struct Totals {
  std::uint64_t steps = 0, episodes = 0;
  double seconds = 0;
  std::vector<double> abs_delta_sum;  // per demon, Σ|δ|
  std::vector<std::uint64_t> episode_lengths;
};

// What one run (fresh or resumed) works with while it learns.
struct Session {
  Session(RunRecord r, LoadedHorde l) : record(std::move(r)), loaded(std::move(l)) {}
  RunRecord record;
  LoadedHorde loaded;
  RunSettings run;
  std::uint64_t config_hash = 0;  // of the resolved config.yaml: checkpoints carry it
  std::unique_ptr<Horde> horde;
  std::unique_ptr<ExperienceWriter> experience;
  std::unique_ptr<MetricsWriter> metrics;
  Totals totals;
  std::int64_t checkpoint_step = -1;  // step of the last checkpoint written or resumed from
  bool resumed = false;
  std::unique_ptr<EpisodeLog> episode_log;  // the control demons' returns per episode
  std::unique_ptr<CsvLog> episodes;         // episodes.csv
  std::unique_ptr<CsvLog> timing;           // timing.csv: step,wall_time every log interval
  std::unique_ptr<ConsoleLog> console;      // console.log: a copy of what the run prints
  IntervalMeans means;                      // run.log.means: the metrics' sums since the last log line
  std::chrono::steady_clock::time_point heartbeat = std::chrono::steady_clock::now();  // status.json last written
};

// Where the run's files stood at a checkpoint (bytes; the experience also in records).
struct FileOffsets {
  std::uint64_t metrics = 0, experience = 0, experience_records = 0, episodes = 0, timing = 0;
};

// Seconds of learning: those of the run before this process (resumed runs) plus this process's.
class RunClock {
 public:
  explicit RunClock(double before) : before_(before), start_(std::chrono::steady_clock::now()) {}
  double operator()() const {
    return before_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  double before_;
  std::chrono::steady_clock::time_point start_;
};

bool wants_rupee(const RunSettings& run) {
  return std::find(run.metrics.begin(), run.metrics.end(), "rupee") != run.metrics.end();
}

// timing.csv: one row "step,wall_time" (seconds since the run began, 3 decimals).
void write_timing(CsvLog& timing, std::uint64_t step, double seconds) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%llu,%.3f", static_cast<unsigned long long>(step), seconds);
  timing.line(buf);
}

// The mean returns of a control demon: over every episode and over the last tenth.
void add_returns(Json& json, const EpisodeLog& log, const std::string& demon) {
  const std::size_t n = log.episodes(), tail = std::max<std::size_t>(1, n / 10);
  for (std::size_t k = 0; k < log.control_demons(); ++k) {
    if (log.demon_name(k) != demon || n == 0) continue;
    json["mean_return"] = log.mean_return_last(k, n);
    json["mean_return_last_tenth"] = log.mean_return_last(k, tail);
  }
}

void write_summary(const RunRecord& record, const Horde& horde, const Environment& env, const Totals& t,
                   const EpisodeLog& episodes, const std::string& status) {
  const auto* known = dynamic_cast<const KnownDynamics*>(&env);  // then the closed-form error too
  Json json = {{"status", status},
               {"steps", t.steps},
               {"episodes", t.episodes},
               {"seconds", t.seconds},
               {"steps_per_second", t.seconds > 0 ? static_cast<double>(t.steps) / t.seconds : 0.0}};
  if (!t.episode_lengths.empty()) {
    const std::size_t n = t.episode_lengths.size(), tail = std::max<std::size_t>(1, n / 10);
    double all = 0, last = 0;
    for (std::size_t k = 0; k < n; ++k) {
      all += static_cast<double>(t.episode_lengths[k]);
      if (k + tail >= n) last += static_cast<double>(t.episode_lengths[k]);
    }
    json["mean_episode_steps"] = all / static_cast<double>(n);
    json["mean_episode_steps_last_tenth"] = last / static_cast<double>(tail);
  }
  Json rows = Json::array();
  const auto& demons = horde.model().demons();
  for (std::size_t d = 0; d < demons.size(); ++d) {
    const DemonReport& r = horde.report(static_cast<Index>(d));
    Json row = {{"name", demons[d].decl.name},
                {"learner", learner_kind_name(demons[d].decl.learner)},
                {"prediction", static_cast<double>(r.prediction)},
                {"td_error", static_cast<double>(r.delta)},
                {"mean_abs_td_error", t.steps ? t.abs_delta_sum[d] / static_cast<double>(t.steps) : 0.0},
                {"ude", static_cast<double>(r.ude)}};
    if (horde.monitors_rupee()) row["rupee"] = static_cast<double>(r.rupee);
    if (known)
      if (const auto error = value_error(horde, static_cast<Index>(d), *known)) row["value_error"] = *error;
    add_returns(row, episodes, demons[d].decl.name);
    rows.push_back(std::move(row));
  }
  json["demons"] = std::move(rows);
  record.write_text("summary.json", json_text(json));
}

// The run's own part of a checkpoint, after the Horde's: totals, episode returns and where
// the files stood.
template <class Archive>
void run_fields(Archive& a, Totals& totals, FileOffsets& files, EpisodeLog& episodes, IntervalMeans& means) {
  a.section("run");
  a.io(totals.steps);
  a.io(totals.episodes);
  a.io(totals.seconds);
  a.io(totals.abs_delta_sum);
  a.io(totals.episode_lengths);
  a.io(files.metrics);
  a.io(files.experience);
  a.io(files.experience_records);
  a.io(files.episodes);
  a.io(files.timing);
  episodes.fields(a);
  means.fields(a);
}

// checkpoint/state.bin: the whole Horde, then the run's totals and file offsets. Replaced
// atomically, so the previous checkpoint survives a crash while this one is written.
void write_checkpoint(Session& s, double seconds) {
  std::filesystem::create_directories(s.record.checkpoint_file().parent_path());
  Totals totals = s.totals;
  totals.steps = s.horde->steps();
  totals.episodes = s.horde->episodes();
  totals.seconds = seconds;
  FileOffsets files{s.metrics->bytes(), s.experience ? s.experience->bytes() : 0,
                    s.experience ? s.experience->records() : 0, s.episodes->bytes(), s.timing->bytes()};
  StateWriter out(s.record.checkpoint_file(), s.config_hash);
  s.horde->save(out);
  run_fields(out, totals, files, *s.episode_log, s.means);
  out.commit();
  s.checkpoint_step = static_cast<std::int64_t>(totals.steps);
  s.record.set_status("running", "", totals.steps, s.checkpoint_step);
}

// The heartbeat: status.json rewritten (with the bytes of metrics.csv known whole) once
// run.record.heartbeat seconds have passed since it was last written.
void beat(Session& s) {
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - s.heartbeat).count() < s.run.heartbeat_seconds) return;
  s.heartbeat = now;
  s.record.set_status("running", "", s.horde->steps(), s.checkpoint_step, static_cast<std::int64_t>(s.metrics->bytes()));
}

// One step: learn, then record the experience, the episode, the totals, the log and the checkpoint.
void step_once(Session& s, const RunClock& clock) {
  Horde& horde = *s.horde;
  const RunSettings& run = s.run;
  const std::uint64_t length = horde.episode_steps() + 1;
  horde.step();
  if (s.experience) s.experience->record(horde);
  s.episode_log->after_step(horde, length, clock(), *s.episodes);
  if (horde.episode_ended()) s.totals.episode_lengths.push_back(length);
  for (std::size_t d = 0; d < s.totals.abs_delta_sum.size(); ++d)
    s.totals.abs_delta_sum[d] += std::abs(static_cast<double>(horde.report(static_cast<Index>(d)).delta));
  if (run.log_means) s.means.add(horde);
  if (horde.steps() % run.log_interval == 0) {
    s.metrics->demon_rows(horde, run.metrics);
    if (run.log_means) s.means.write_rows(*s.metrics, horde);
    write_timing(*s.timing, horde.steps(), clock());
  }
  if (run.checkpoint_every > 0 && horde.steps() % run.checkpoint_every == 0) write_checkpoint(s, clock());
  if ((horde.steps() & 255) == 0) beat(s);
}

// The reason an interrupted run records; it checkpoints first when the run checkpoints.
std::string stop_on_interrupt(Session& s, const RunClock& clock) {
  std::string reason = "interrupted (SIGINT/SIGTERM) at step " + std::to_string(s.horde->steps());
  if (s.run.checkpoint_every > 0) {
    if (static_cast<std::int64_t>(s.horde->steps()) != s.checkpoint_step) write_checkpoint(s, clock());
    reason += "; resume with: horde run --resume " + s.record.folder().string();
  }
  return reason;
}

// After the loop: a done run that checkpoints keeps its final state (so that it can be
// extended, and evaluated) before the last log line; then every file flushed, summary.json,
// meta.json's end and status.json. A record that cannot be written fails the run: `status`
// and `reason` say so, and what can still be written is.
void close_records(Session& s, const RunClock& clock, std::string& status, std::string& reason) {
  Horde& horde = *s.horde;
  s.totals.steps = horde.steps();
  s.totals.episodes = horde.episodes();
  s.totals.seconds = clock();
  auto attempt = [&](auto&& write) { attempt_write(status, reason, write); };

  if (status == "done" && s.run.checkpoint_every > 0 && static_cast<std::int64_t>(horde.steps()) != s.checkpoint_step)
    attempt([&] { write_checkpoint(s, s.totals.seconds); });
  attempt([&] {
    if (horde.steps() % s.run.log_interval != 0 && horde.steps() > 0) {
      s.metrics->demon_rows(horde, s.run.metrics);
      if (s.run.log_means) s.means.write_rows(*s.metrics, horde);
      write_timing(*s.timing, horde.steps(), s.totals.seconds);
    }
    s.metrics->flush();
    s.episodes->flush();
    s.timing->flush();
    if (s.experience) s.experience->flush();
  });
  attempt([&] { finish_meta(s.record, status); });
  attempt([&] { write_summary(s.record, horde, *s.loaded.compiled.environment, s.totals, *s.episode_log, status); });
  try {
    s.record.set_status(status, reason, s.totals.steps, s.checkpoint_step);
  } catch (const std::exception& e) {
    status = "failed";
    reason += std::string("; and the status cannot be recorded: ") + e.what();
  }
}

// The console's last lines: totals, the mean episode length and returns over the last tenth.
void print_outcome(const Session& s, const std::string& status, const std::string& reason) {
  const Totals& totals = s.totals;
  std::cout << "run " << status << ": " << totals.steps << " steps, " << totals.episodes << " episodes, "
            << s.horde->model().demons().size() << " demons in " << totals.seconds << " s\n";
  if (!totals.episode_lengths.empty()) {
    const std::size_t n = totals.episode_lengths.size(), tail = std::max<std::size_t>(1, n / 10);
    double last = 0;
    for (std::size_t k = n - tail; k < n; ++k) last += static_cast<double>(totals.episode_lengths[k]);
    std::cout << "mean steps per episode, last " << tail << " episodes: " << last / static_cast<double>(tail) << "\n";
    for (std::size_t k = 0; k < s.episode_log->control_demons(); ++k)
      std::cout << "mean return of " << s.episode_log->demon_name(k) << ", last " << tail
                << " episodes: " << s.episode_log->mean_return_last(k, tail) << "\n";
  }
  if (status != "done") std::cerr << "horde: run " << status << ": " << reason << "\n";
  std::cout << "results: " << s.record.folder().string() << "\n";
}

// The step loop, shared by fresh and resumed runs; writes summary.json and status.json. The
// exit status: 0 done, 1 failed, 130 interrupted.
int learn(Session& s, const CommandLine& c) {
  Horde& horde = *s.horde;
  const RunSettings& run = s.run;
  Progress progress(run.steps, !c.quiet);
  InterruptGuard guard;
  std::string status = "done", reason;
  const RunClock clock(s.totals.seconds);
  try {
    if (!s.resumed) {
      horde.start();
      if (s.experience) s.experience->record(horde);
    }
    while ((run.steps == 0 || horde.steps() < run.steps) && (run.episodes == 0 || horde.episodes() < run.episodes)) {
      if (interrupted) {
        status = "interrupted";
        reason = stop_on_interrupt(s, clock);
        break;
      }
      step_once(s, clock);
      progress.update(horde.steps(), horde.episodes());
    }
  } catch (const EndOfExperience&) {
    // a replay ran out of recorded steps: the run is complete
  } catch (const std::exception& e) {
    // SIGINT while Lua ran stops that Lua with an error: the run was interrupted, not broken
    // (no checkpoint now: the step was left half done; --resume starts from the last one).
    status = interrupted ? "interrupted" : "failed";
    reason = interrupted ? "interrupted (SIGINT/SIGTERM) during step " + std::to_string(horde.steps() + 1) : e.what();
  }
  progress.finish(horde.steps(), horde.episodes());
  close_records(s, clock, status, reason);
  print_outcome(s, status, reason);
  if (status == "interrupted") return kInterruptedExit;
  return status == "done" ? 0 : 1;
}

// Fails before the first step when checkpoints are asked for and the environment cannot give them.
void require_checkpointable(const RunSettings& run, const Environment& env) {
  if (run.checkpoint_every > 0 && !env.checkpointable())
    throw UsageError("run.checkpoint_every = " + std::to_string(run.checkpoint_every) + ": the environment '" +
                     env.name() + "' cannot be checkpointed; set run.checkpoint_every=0");
}

// Refuses an extension that does not make a finished run longer (run.steps or run.episodes
// beyond what it has done); a run that is not done may simply go on.
void check_extension(const RunRecord& record, const RunSettings& run, const Horde& horde) {
  if (record.status() != "done") return;
  const bool more_steps = run.steps > horde.steps(), more_episodes = run.episodes > horde.episodes();
  const bool unbounded = run.steps == 0 && run.episodes == 0;
  if (!more_steps && !more_episodes && !unbounded)
    throw UsageError(record.folder().string() + ": the run is done after " + std::to_string(horde.steps()) + " steps and " +
                     std::to_string(horde.episodes()) + " episodes; to extend it, give a larger run.steps or run.episodes");
}

int resume_run(const CommandLine& c) {
  RunRecord record = RunRecord::reopen(c.resume, !c.overrides.empty());
  ResumedConfig config = load_resumed_config(record, c.overrides);
  if (auto* soccer = dynamic_cast<const soccer::SoccerRolesEnvironment*>(config.loaded.compiled.environment.get()))
    return resume_role_series(c, std::move(record), config, *soccer);
  Session s(std::move(record), std::move(config.loaded));
  s.config_hash = config.checkpoint_hash;
  s.resumed = true;
  s.run = s.loaded.compiled.run;
  if (c.threads) s.run.threads = *c.threads;
  Environment& env = *s.loaded.compiled.environment;
  require_checkpointable(s.run, env);
  // Everything is read and checked before the folder is touched: a bad checkpoint leaves it as it was.
  StateReader in(s.record.checkpoint_file(), s.config_hash);
  s.horde = std::make_unique<Horde>(*s.loaded.compiled.model, env, s.run.seed, s.run.threads);
  if (auto* source = dynamic_cast<ActionSource*>(&env)) s.horde->set_action_source(source);
  if (wants_rupee(s.run)) s.horde->monitor_rupee();
  s.horde->load(in);
  s.episode_log = std::make_unique<EpisodeLog>(s.horde->model());
  FileOffsets files;
  if (s.run.log_means) s.means.track(*s.horde, s.run.metrics);
  run_fields(in, s.totals, files, *s.episode_log, s.means);
  in.finish();
  if (s.totals.abs_delta_sum.size() != s.horde->model().demons().size()) in.fail("the run totals do not match the demons");
  if (!config.extension.empty()) check_extension(s.record, s.run, *s.horde);
  s.checkpoint_step = static_cast<std::int64_t>(s.horde->steps());
  record_extension(s.record, config);
  s.config_hash = hash_name(config.yaml);  // the checkpoints from here on carry the config it goes on with
  s.console = std::make_unique<ConsoleLog>(s.record.path("console.log"));
  const std::string dropped = dropped_after_checkpoint(
      {{s.record.path("metrics.csv"), files.metrics}, {s.record.path("episodes.csv"), files.episodes},
       {s.record.path("timing.csv"), files.timing}, {s.record.path("experience.hxp"), files.experience}},
      "step " + std::to_string(s.horde->steps()));
  if (!dropped.empty()) std::cerr << dropped << "\n";
  s.metrics = std::make_unique<MetricsWriter>(s.record.path("metrics.csv"), files.metrics);
  s.episodes = std::make_unique<CsvLog>(s.record.path("episodes.csv"), files.episodes);
  s.timing = std::make_unique<CsvLog>(s.record.path("timing.csv"), files.timing);
  if (s.run.record_trajectory)
    s.experience = std::make_unique<ExperienceWriter>(s.record.path("experience.hxp").string(), env.signals(),
                                                      files.experience, files.experience_records);
  const std::string what = config.extension.empty() ? "resumed" : "extended";
  s.record.set_status("running", what + " at step " + std::to_string(s.horde->steps()), s.horde->steps(),
                      s.checkpoint_step);
  if (!c.quiet) std::cerr << (config.extension.empty() ? "resuming " : "extending ") << s.record.folder().string()
                          << " at step " << s.horde->steps() << "\n";
  return learn(s, c);
}

// A hint when an override that failed looks like a multirun list (`run.seed=1,2,3` without -m).
void hint_multirun(const std::vector<std::string>& overrides) {
  for (const std::string& o : overrides) {
    const auto parts = split_override(o);
    std::string error;
    if (parts && sweep_values(parts->second, &error)) {
      std::cerr << "note: '" << o << "' sets one value; to run once per value, add -m (horde run -m CONFIG " << o << ")\n";
      return;
    }
  }
}

}  // namespace

int run_command(const CommandLine& c) {
  if (!c.resume.empty()) return resume_run(c);
  const std::string& path = c.positional[0];
  LoadedHorde loaded = load_horde(path, c.overrides, true);
  RunSettings run = loaded.config.ok() ? loaded.compiled.run : RunSettings{};
  if (!loaded.ok()) {
    // Bad input: the report goes to stderr and no run folder is made, so a retry may use the same --out.
    std::cerr << loaded.config.diagnostics.report();
    hint_multirun(c.overrides);
    return 2;
  }
  if (c.threads) run.threads = *c.threads;
  if (auto* soccer = dynamic_cast<const soccer::SoccerRolesEnvironment*>(loaded.compiled.environment.get()))
    return run_role_series(c, loaded, run, *soccer);
  if (loaded.compiled.environment->driven_from_outside())
    throw UsageError(path + ": the '" + loaded.compiled.environment->name() +
                     "' environment is driven from outside (Python: horde.Horde(horde.load(CONFIG)).start/step, "
                     "python/README.md); `horde run` has no time steps to give it");
  require_checkpointable(run, *loaded.compiled.environment);
  const std::string yaml = recorded_yaml(loaded.config.spec);
  Session s(RunRecord(c.out, config_name(path), run.runs_folder), std::move(loaded));
  s.run = run;
  s.config_hash = hash_name(yaml);
  write_run_inputs(s.record, c, s.loaded, yaml, run);
  s.console = std::make_unique<ConsoleLog>(s.record.path("console.log"));

  Environment& env = *s.loaded.compiled.environment;
  s.horde = std::make_unique<Horde>(*s.loaded.compiled.model, env, run.seed, run.threads);
  if (auto* source = dynamic_cast<ActionSource*>(&env)) s.horde->set_action_source(source);
  if (wants_rupee(s.run)) s.horde->monitor_rupee();
  if (run.record_trajectory)
    s.experience = std::make_unique<ExperienceWriter>(s.record.path("experience.hxp").string(), env.signals(),
                                                      env.num_actions());
  s.metrics = std::make_unique<MetricsWriter>(s.record.path("metrics.csv"));
  s.episode_log = std::make_unique<EpisodeLog>(s.horde->model());
  s.episodes = std::make_unique<CsvLog>(s.record.path("episodes.csv"), s.episode_log->header());
  s.timing = std::make_unique<CsvLog>(s.record.path("timing.csv"), "step,wall_time\n");
  s.totals.abs_delta_sum.assign(s.horde->model().demons().size(), 0);
  if (run.log_means) s.means.track(*s.horde, run.metrics);
  return learn(s, c);
}

}  // namespace horde
