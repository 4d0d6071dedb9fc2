// The folder a run writes (<run.record.folder>/<config-name>/<timestamp>/ unless --out; the
// folder defaults to runs): the resolved config, the overrides, copies of every Lua file,
// meta.json, metrics.csv, timing.csv, episodes.csv, summary.json and status.json. A folder is never reused: an existing non-empty --out is refused, and a
// timestamped folder that exists gets a -2, -3, ... suffix.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "apps/horde/utc_time.h"

namespace horde {

// What status.json says. A running process rewrites it every run.record.heartbeat seconds (its
// heartbeat), so a run whose process died without a word (SIGKILL, a crash, a lost node) is
// recognisable: status "running", but its process is gone (same host) or its heartbeat is stale.
struct RunStatus {
  std::string status;                // running, done, interrupted, failed ("" when there is none)
  std::string reason;                // why it stopped, or what a running run is doing
  std::uint64_t steps = 0;           // steps done (games for a soccer series)
  std::int64_t checkpoint_step = -1; // step (game) of the last checkpoint; -1: none
  std::int64_t metrics_bytes = -1;   // metrics.csv bytes known whole at the last update; -1: not recorded
  std::int64_t pid = -1;             // the process that wrote it
  std::string host;                  // where that process runs
  std::string updated;               // when it was written (UTC, ISO 8601)
  // "running" written by a process that no longer exists on this host.
  bool abandoned() const;
};

// The status.json of the run folder `folder` (status "" when it has none); std::runtime_error
// naming the file when it is not a run status.
RunStatus read_run_status(const std::filesystem::path& folder);

class RunRecord {
 public:
  // Creates the folder; std::runtime_error with the path and the reason when it cannot.
  // `out` empty: <runs_folder>/<config_name>/<UTC timestamp> (relative: below the current directory).
  RunRecord(const std::string& out, const std::string& config_name, const std::string& runs_folder = "runs");
  // Reopens an existing run folder for --resume (status running, interrupted or failed; also
  // done when `extending`, a longer run asked for): std::runtime_error when it is missing, done
  // (and not extending), still running (its process alive on this host), or holds no checkpoint.
  static RunRecord reopen(const std::string& folder, bool extending = false);
  // An existing run folder whatever its status, to read (`horde evaluate`): std::runtime_error
  // when it is missing or (with `need_checkpoint`) holds no checkpoint.
  static RunRecord open_finished(const std::string& folder, bool need_checkpoint = true);

  const std::filesystem::path& folder() const noexcept { return folder_; }
  std::filesystem::path path(const std::string& name) const { return folder_ / name; }
  std::filesystem::path checkpoint_file() const { return folder_ / "checkpoint" / "state.bin"; }  // the last checkpoint
  std::string read_text(const std::string& name) const;  // a whole file of the folder ("" when missing)

  void write_text(const std::string& name, const std::string& text) const;  // whole file, atomically
  void copy_in(const std::string& source, const std::string& name) const;   // a copy of a file used
  // status.json: {"status": running|done|interrupted|failed, "reason", "steps"[, "checkpoint_step"][,
  // "metrics_bytes"], "pid", "host", "updated"}, atomically replaced. checkpoint_step: the step of the
  // last checkpoint (-1: none, not written); metrics_bytes likewise.
  void set_status(const std::string& status, const std::string& reason, std::uint64_t steps,
                  std::int64_t checkpoint_step = -1, std::int64_t metrics_bytes = -1) const;
  RunStatus read_status() const;  // status.json as recorded (status "" when there is none)
  std::string status() const { return read_status().status; }

 private:
  explicit RunRecord(std::filesystem::path folder) : folder_(std::move(folder)) {}
  std::filesystem::path folder_;
};

class Horde;  // core/horde/horde.h

// metrics.csv in long format: step,demon,metric,value.
class MetricsWriter {
 public:
  explicit MetricsWriter(const std::filesystem::path& file, bool append = false);  // writes the header when new
  // Reopens `file` for a resumed run, cut back to its first `bytes` (a checkpoint's offset):
  // rows written after the checkpoint are dropped, so none is duplicated or lost.
  MetricsWriter(const std::filesystem::path& file, std::uint64_t bytes);
  void row(std::uint64_t step, const std::string& demon, const char* metric, double value);
  void check();  // std::runtime_error naming the file when a write has failed (disk full)
  // One row per demon of `horde` and metric of `wanted` (prediction, td_error, ude, rupee) at
  // its step count; demon names get `prefix` (a series' "agent1.").
  void demon_rows(const Horde& horde, const std::vector<std::string>& wanted, const std::string& prefix = "");
  void flush() { out_.flush(); check(); }

  std::uint64_t bytes();  // the file's size with every row so far written (flushes)

 private:
  std::ofstream out_;
  std::filesystem::path file_;
};

}  // namespace horde
