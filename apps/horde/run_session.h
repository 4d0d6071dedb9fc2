// `horde run` of a config that the Horde drives itself (run_command.cpp): what a run works
// with while it learns, fresh (run_command.cpp) or resumed from its checkpoint (resume.cpp),
// and the step loop both share. A soccer series has its own (series_run.h).
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "apps/horde/command_line.h"
#include "apps/horde/console_log.h"
#include "apps/horde/csv_log.h"
#include "apps/horde/episode_log.h"
#include "apps/horde/interval_means.h"
#include "apps/horde/load_horde.h"
#include "apps/horde/run_record.h"
#include "core/horde/experience_log.h"
#include "core/horde/horde.h"

namespace horde {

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

// Whether run.log.metrics asks for RUPEE (the Horde then monitors it).
bool wants_rupee(const RunSettings& run);
// Fails before the first step when checkpoints are asked for and the environment cannot give them.
void require_checkpointable(const RunSettings& run, const Environment& env);

// The step loop, shared by fresh and resumed runs; writes summary.json and status.json. The
// exit status: 0 done, 1 failed, 130 interrupted.
int learn(Session& s, const CommandLine& c);

// horde run --resume DIR (resume.cpp): continues the run of DIR from its last checkpoint, or
// extends a finished one (a soccer series: resume_role_series).
int resume_run(const CommandLine& c);

}  // namespace horde
