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
#include "apps/horde/run_session.h"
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

bool wants_rupee(const RunSettings& run) {
  return std::find(run.metrics.begin(), run.metrics.end(), "rupee") != run.metrics.end();
}

void require_checkpointable(const RunSettings& run, const Environment& env) {
  if (run.checkpoint_every > 0 && !env.checkpointable())
    throw UsageError("run.checkpoint_every = " + std::to_string(run.checkpoint_every) + ": the environment '" +
                     env.name() + "' cannot be checkpointed; set run.checkpoint_every=0");
}

namespace {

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
  record_final_status(s.record, status, reason, s.totals.steps, s.checkpoint_step);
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
