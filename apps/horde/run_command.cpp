// horde run: load, compile, learn, and keep a record of the run.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <sstream>

#include "apps/horde/build_info.h"
#include "apps/horde/commands.h"
#include "apps/horde/json_writer.h"
#include "apps/horde/load_horde.h"
#include "apps/horde/progress.h"
#include "apps/horde/run_record.h"
#include "apps/horde/soccer_run.h"
#include "core/horde/experience_log.h"
#include "core/horde/horde.h"
#include "core/rng.h"
#include "dsl/canonical_yaml.h"

namespace horde {
namespace {

std::atomic<bool> interrupted{false};

extern "C" void on_interrupt(int) { interrupted = true; }

// Restores the previous SIGINT/SIGTERM handlers when the run ends.
class InterruptGuard {
 public:
  InterruptGuard() {
    interrupted = false;
    old_int_ = std::signal(SIGINT, on_interrupt);
    old_term_ = std::signal(SIGTERM, on_interrupt);
  }
  ~InterruptGuard() {
    std::signal(SIGINT, old_int_);
    std::signal(SIGTERM, old_term_);
  }

 private:
  void (*old_int_)(int);
  void (*old_term_)(int);
};

std::string hex(std::uint64_t x) {
  std::ostringstream out;
  out << std::hex << x;
  return out.str();
}

std::string host_name() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

void write_meta(const RunRecord& record, const CommandLine& c, const LoadedHorde& loaded, const std::string& yaml,
                const RunSettings& run, std::size_t threads) {
  std::ostringstream text;
  JsonWriter json(text);
  json.begin_object()
      .field("config", c.positional[0])
      .field("config_hash", hex(hash_name(yaml)))
      .field("git_commit", build_commit())
      .field("git_dirty", build_dirty())
      .field("seed", run.seed)
      .field("threads", static_cast<std::uint64_t>(threads))
      .field("host", host_name())
      .field("compiler", build_compiler())
      .field("build_type", build_type())
      .field("real", sizeof(Real) == 4 ? "float32" : "float64");
  json.key("overrides").begin_array();
  for (const auto& o : c.overrides) json.value(o);
  json.end_array();
  json.key("files").begin_array();
  for (const auto& f : loaded.config.files) json.value(f);
  json.end_array();
  json.end_object();
  record.write_text("meta.json", text.str());
}

// Copies the config's files (the Lua ones under lua/, the others under config/).
void copy_files(const RunRecord& record, const LoadedHorde& loaded) {
  for (const auto& f : loaded.config.files) {
    const std::filesystem::path p(f);
    const bool lua = p.extension() == ".lua";
    record.copy_in(f, (lua ? "lua/" : "config/") + p.filename().string());
  }
}

struct Totals {
  std::uint64_t steps = 0, episodes = 0;
  double seconds = 0;
  std::vector<double> abs_delta_sum;  // per demon, Σ|δ|
  std::vector<std::uint64_t> episode_lengths;
};

void write_metrics(MetricsWriter& metrics, const Horde& horde, const std::vector<std::string>& wanted) {
  const auto& demons = horde.model().demons();
  for (std::size_t d = 0; d < demons.size(); ++d) {
    const DemonReport& r = horde.report(static_cast<Index>(d));
    for (const auto& m : wanted) {
      if (m == "prediction") metrics.row(horde.steps(), demons[d].decl.name, "prediction", r.prediction);
      else if (m == "td_error") metrics.row(horde.steps(), demons[d].decl.name, "td_error", r.delta);
      else if (m == "ude") metrics.row(horde.steps(), demons[d].decl.name, "ude", r.ude);
    }
  }
}

void write_summary(const RunRecord& record, const Horde& horde, const Totals& t, const std::string& status) {
  std::ostringstream text;
  JsonWriter json(text);
  json.begin_object()
      .field("status", status)
      .field("steps", t.steps)
      .field("episodes", t.episodes)
      .field("seconds", t.seconds)
      .field("steps_per_second", t.seconds > 0 ? static_cast<double>(t.steps) / t.seconds : 0.0);
  if (!t.episode_lengths.empty()) {
    const std::size_t n = t.episode_lengths.size(), tail = std::max<std::size_t>(1, n / 10);
    double all = 0, last = 0;
    for (std::size_t k = 0; k < n; ++k) {
      all += static_cast<double>(t.episode_lengths[k]);
      if (k + tail >= n) last += static_cast<double>(t.episode_lengths[k]);
    }
    json.field("mean_episode_steps", all / static_cast<double>(n))
        .field("mean_episode_steps_last_tenth", last / static_cast<double>(tail));
  }
  json.key("demons").begin_array();
  const auto& demons = horde.model().demons();
  for (std::size_t d = 0; d < demons.size(); ++d) {
    const DemonReport& r = horde.report(static_cast<Index>(d));
    json.begin_object()
        .field("name", demons[d].decl.name)
        .field("learner", learner_kind_name(demons[d].decl.learner))
        .field("prediction", static_cast<double>(r.prediction))
        .field("td_error", static_cast<double>(r.delta))
        .field("mean_abs_td_error", t.steps ? t.abs_delta_sum[d] / static_cast<double>(t.steps) : 0.0)
        .field("ude", static_cast<double>(r.ude))
        .end_object();
  }
  json.end_array().end_object();
  record.write_text("summary.json", text.str());
}

}  // namespace

int run_command(const CommandLine& c) {
  if (!c.resume.empty())
    throw UsageError("--resume: this build records no checkpoints yet, so there is nothing to resume from");
  const std::string& path = c.positional[0];
  if (is_soccer_match_file(path)) return run_soccer_match(c);
  LoadedHorde loaded = load_horde(path, c.overrides, true);
  RunSettings run = loaded.config.ok() ? loaded.compiled.run : RunSettings{};
  if (!loaded.ok()) {
    // Bad input: the report goes to stderr and, as the only file, into the run folder.
    std::cerr << loaded.config.diagnostics.report();
    try {
      RunRecord record(c.out, config_name(path));
      record.write_text("errors.txt", loaded.config.diagnostics.report());
      std::cerr << "error report: " << record.path("errors.txt").string() << "\n";
    } catch (const std::exception& e) {
      std::cerr << "horde: error: " << e.what() << "\n";
    }
    return 2;
  }
  if (c.threads) run.threads = *c.threads;
  const std::string yaml = print_yaml(loaded.config.spec);
  RunRecord record(c.out.empty() ? "" : c.out, config_name(path));
  record.set_status("running", "", 0);
  record.write_text("config.yaml", yaml);
  std::string overrides_text;
  for (const auto& o : c.overrides) overrides_text += o + "\n";
  record.write_text("overrides.txt", overrides_text);
  copy_files(record, loaded);
  write_meta(record, c, loaded, yaml, run, run.threads);

  Environment& env = *loaded.compiled.environment;
  Horde horde(*loaded.compiled.model, env, run.seed, run.threads);
  if (auto* source = dynamic_cast<ActionSource*>(&env)) horde.set_action_source(source);
  std::unique_ptr<ExperienceWriter> experience;
  if (run.record_trajectory)
    experience = std::make_unique<ExperienceWriter>(record.path("experience.hxp").string(), env.signals(),
                                                    env.num_actions());
  MetricsWriter metrics(record.path("metrics.csv"));
  Totals totals;
  totals.abs_delta_sum.assign(horde.model().demons().size(), 0);
  Progress progress(run.steps, !c.quiet);
  InterruptGuard guard;
  std::string status = "done", reason;
  const auto start = std::chrono::steady_clock::now();
  try {
    horde.start();
    if (experience) experience->record(horde);
    while ((run.steps == 0 || horde.steps() < run.steps) && (run.episodes == 0 || horde.episodes() < run.episodes)) {
      if (interrupted) {
        status = "failed";
        reason = "interrupted (SIGINT/SIGTERM) at step " + std::to_string(horde.steps());
        break;
      }
      const std::uint64_t before = horde.episode_steps();
      horde.step();
      if (experience) experience->record(horde);
      if (horde.episode_ended()) totals.episode_lengths.push_back(before + 1);
      for (std::size_t d = 0; d < totals.abs_delta_sum.size(); ++d)
        totals.abs_delta_sum[d] += std::abs(static_cast<double>(horde.report(static_cast<Index>(d)).delta));
      if (horde.steps() % run.log_interval == 0) write_metrics(metrics, horde, run.metrics);
      progress.update(horde.steps(), horde.episodes());
    }
  } catch (const EndOfExperience&) {
    // a replay ran out of recorded steps: the run is complete
  } catch (const std::exception& e) {
    status = "failed";
    reason = e.what();
  }
  totals.steps = horde.steps();
  totals.episodes = horde.episodes();
  totals.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.finish(totals.steps, totals.episodes);
  if (horde.steps() % run.log_interval != 0 && horde.steps() > 0) write_metrics(metrics, horde, run.metrics);
  metrics.flush();
  if (experience) experience->flush();
  write_summary(record, horde, totals, status);
  record.set_status(status, reason, totals.steps);
  std::cout << "run " << status << ": " << totals.steps << " steps, " << totals.episodes << " episodes, "
            << horde.model().demons().size() << " demons in " << totals.seconds << " s\n";
  if (!totals.episode_lengths.empty()) {
    const std::size_t n = totals.episode_lengths.size(), tail = std::max<std::size_t>(1, n / 10);
    double last = 0;
    for (std::size_t k = n - tail; k < n; ++k) last += static_cast<double>(totals.episode_lengths[k]);
    std::cout << "mean steps per episode, last " << tail << " episodes: " << last / static_cast<double>(tail) << "\n";
  }
  if (status != "done") std::cerr << "horde: run failed: " << reason << "\n";
  std::cout << "results: " << record.folder().string() << "\n";
  return status == "done" ? 0 : 1;
}

}  // namespace horde
