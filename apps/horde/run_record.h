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

namespace horde {

// Now in UTC as a folder name: 2026-12-19T21-40-00Z.
std::string utc_timestamp();

class RunRecord {
 public:
  // Creates the folder; std::runtime_error with the path and the reason when it cannot.
  // `out` empty: <runs_folder>/<config_name>/<UTC timestamp> (relative: below the current directory).
  RunRecord(const std::string& out, const std::string& config_name, const std::string& runs_folder = "runs");
  // Reopens an existing run folder for --resume (status running, interrupted or failed):
  // std::runtime_error when it is missing, its status is "done", or it holds no checkpoint.
  static RunRecord reopen(const std::string& folder);
  // An existing run folder whatever its status, to read (`horde evaluate`): std::runtime_error
  // when it is missing or holds no checkpoint.
  static RunRecord open_finished(const std::string& folder);

  const std::filesystem::path& folder() const noexcept { return folder_; }
  std::filesystem::path path(const std::string& name) const { return folder_ / name; }
  std::filesystem::path checkpoint_file() const { return folder_ / "checkpoint" / "state.bin"; }  // the last checkpoint
  std::string read_text(const std::string& name) const;  // a whole file of the folder ("" when missing)

  void write_text(const std::string& name, const std::string& text) const;  // whole file, atomically
  void copy_in(const std::string& source, const std::string& name) const;   // a copy of a file used
  // status.json: {"status": running|done|interrupted|failed, "reason": ..., "steps": n[, "checkpoint_step": c]};
  // atomically replaced. checkpoint_step: the step of the last checkpoint (-1: none, not written).
  void set_status(const std::string& status, const std::string& reason, std::uint64_t steps,
                  std::int64_t checkpoint_step = -1) const;
  std::string status() const;  // the recorded status ("" when there is none)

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
  // One row per demon of `horde` and metric of `wanted` (prediction, td_error, ude, rupee) at
  // its step count; demon names get `prefix` (a series' "agent1.").
  void demon_rows(const Horde& horde, const std::vector<std::string>& wanted, const std::string& prefix = "");
  void flush() { out_.flush(); }
  std::uint64_t bytes();  // the file's size with every row so far written (flushes)

 private:
  std::ofstream out_;
  std::filesystem::path file_;
};

}  // namespace horde
