// horde run --resume DIR: a run continued from its last checkpoint, bit-identically, or a
// finished run extended (a larger run.steps, run.episodes; a soccer series: environment.games).
// Everything is read and checked before the folder is touched.
#include <iostream>
#include <memory>

#include "apps/horde/recorded_config.h"
#include "apps/horde/run_session.h"
#include "apps/horde/series_run.h"
#include "core/horde/state_archive.h"
#include "core/rng.h"
#include "soccer/soccer_roles.h"

namespace horde {
namespace {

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

}  // namespace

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

}  // namespace horde
