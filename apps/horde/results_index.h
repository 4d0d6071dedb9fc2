// The results index of a sweep, SWEEP/index.sqlite: one row per run (sweep, variant, seed,
// config hash, status, folder, final metrics as JSON) in `runs`, and the same metrics one a
// row in `metrics`, so that sweeps can be queried and combined with plain SQL:
//   SELECT variant, AVG(value) FROM metrics WHERE metric = 'mean_episode_steps_last_tenth' GROUP BY variant;
// Each row is written in one transaction as its cell finishes (a rerun replaces it), so a
// killed cell or sweep leaves every other row intact. Several processes may write at once
// (run-cell on a shared folder): writers wait for the lock (busy timeout).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "apps/horde/sweep_folder.h"

struct sqlite3;  // sqlite3.h, included by the .cpp only

namespace horde {

// One run's row.
struct IndexRow {
  std::string sweep;        // the sweep's name
  std::string variant;      // the variant's name
  std::uint64_t seed = 0;   // run.seed
  std::string config_hash;  // meta.json's config_hash ("" when the run never started)
  std::string status;       // done, failed, interrupted, killed
  std::string folder;       // the run folder, relative to the sweep folder
  std::vector<std::pair<std::string, double>> metrics;  // final metrics (summary.json paths)
};

// The open index of one sweep folder.
class ResultsIndex {
 public:
  // Opens (creating the tables if needed) the index at `file`; std::runtime_error on failure.
  explicit ResultsIndex(const std::filesystem::path& file);
  ~ResultsIndex();
  ResultsIndex(const ResultsIndex&) = delete;
  ResultsIndex& operator=(const ResultsIndex&) = delete;

  // Writes (or replaces) the row of (sweep, variant, seed) and its metrics, atomically.
  void record(const IndexRow& row);

 private:
  void exec(const std::string& sql);  // runs SQL without parameters; std::runtime_error on failure
  sqlite3* db_ = nullptr;
  std::filesystem::path file_;
};

// The row of a sweep cell: its metrics (the sweep's, else the defaults) from its run folder.
IndexRow cell_row(const SweepRecord& sweep, const SweepCell& cell, const std::string& status);

}  // namespace horde
