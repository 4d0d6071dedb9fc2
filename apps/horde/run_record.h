// The folder a run writes (runs/<config-name>/<timestamp>/ unless --out): the resolved
// config, the overrides, copies of every Lua file, meta.json, metrics.csv, summary.json and
// status.json. A folder is never reused: an existing non-empty --out is refused, and a
// timestamped folder that exists gets a -2, -3, ... suffix.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace horde {

class RunRecord {
 public:
  // Creates the folder; std::runtime_error with the path and the reason when it cannot.
  // `out` empty: runs/<config_name>/<UTC timestamp> below the current directory.
  RunRecord(const std::string& out, const std::string& config_name);
  // Reopens an existing run folder for --resume (its status must not be "done").
  static RunRecord reopen(const std::string& folder);

  const std::filesystem::path& folder() const noexcept { return folder_; }
  std::filesystem::path path(const std::string& name) const { return folder_ / name; }

  void write_text(const std::string& name, const std::string& text) const;  // whole file, atomically
  void copy_in(const std::string& source, const std::string& name) const;   // a copy of a file used
  // status.json: {"status": running|done|failed, "reason": ..., "steps": n}; atomically replaced.
  void set_status(const std::string& status, const std::string& reason, std::uint64_t steps) const;
  std::string status() const;  // the recorded status ("" when there is none)

 private:
  explicit RunRecord(std::filesystem::path folder) : folder_(std::move(folder)) {}
  std::filesystem::path folder_;
};

// metrics.csv in long format: step,demon,metric,value.
class MetricsWriter {
 public:
  explicit MetricsWriter(const std::filesystem::path& file, bool append = false);  // writes the header when new
  void row(std::uint64_t step, const std::string& demon, const char* metric, double value);
  void flush() { out_.flush(); }

 private:
  std::ofstream out_;
  std::filesystem::path file_;
};

}  // namespace horde
