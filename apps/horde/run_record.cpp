#include "apps/horde/run_record.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "apps/horde/checked_files.h"
#include "apps/horde/csv_log.h"
#include "apps/horde/json_file.h"
#include "core/horde/horde.h"

namespace horde {
namespace fs = std::filesystem;

namespace {

std::string this_host() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

}  // namespace

bool RunStatus::abandoned() const {
  if (status != "running" || pid <= 0 || host != this_host()) return false;
  return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

RunRecord::RunRecord(const std::string& out, const std::string& config_name, const std::string& runs_folder) {
  std::error_code ec;
  if (!out.empty()) {
    folder_ = out;
    if (fs::exists(folder_) && !fs::is_directory(folder_))
      throw std::runtime_error(out + ": --out names an existing file, not a folder; name a new or empty folder");
    if (fs::exists(folder_) && !fs::is_empty(folder_, ec))
      throw std::runtime_error(out + ": the run folder exists and is not empty; refusing to overwrite it");
  } else {
    const fs::path base = fs::path(runs_folder) / config_name / utc_timestamp();
    folder_ = base;
    for (int k = 2; fs::exists(folder_); ++k) folder_ = base.string() + "-" + std::to_string(k);
  }
  fs::create_directories(folder_, ec);
  if (ec) throw std::runtime_error(folder_.string() + ": cannot create the run folder: " + ec.message());
}

RunRecord RunRecord::reopen(const std::string& folder, bool extending) {
  if (!fs::is_directory(folder)) throw std::runtime_error(folder + ": no such run folder to resume");
  RunRecord record{fs::path(folder)};
  const RunStatus status = record.read_status();
  if (status.status == "done" && !extending)
    throw std::runtime_error(folder + ": the run is done; there is nothing to resume (to go on longer, resume it with "
                             "a larger run.steps, run.episodes or environment.games)");
  if (status.status == "running" && status.host == this_host() && status.pid > 0 && !status.abandoned() &&
      status.pid != static_cast<std::int64_t>(::getpid()))
    throw std::runtime_error(folder + ": the run is still running (pid " + std::to_string(status.pid) +
                             "); stop it before resuming");
  if (!fs::exists(record.checkpoint_file()))
    throw std::runtime_error(folder + ": no checkpoint to resume from (" + record.checkpoint_file().string() +
                             " is missing: the run needs run.checkpoint_every > 0)");
  return record;
}

RunRecord RunRecord::open_finished(const std::string& folder, bool need_checkpoint) {
  if (!fs::is_directory(folder)) throw std::runtime_error(folder + ": no such run folder");
  RunRecord record{fs::path(folder)};
  if (need_checkpoint && !fs::exists(record.checkpoint_file()))
    throw std::runtime_error(folder + ": no learned weights to evaluate (" + record.checkpoint_file().string() +
                             " is missing: the run needs run.checkpoint_every > 0)");
  return record;
}

std::string RunRecord::read_text(const std::string& name) const {
  std::ifstream in(path(name), std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void RunRecord::write_text(const std::string& name, const std::string& text) const {
  write_file_atomically(path(name), text);
}

void RunRecord::copy_in(const std::string& source, const std::string& name) const {
  copy_file_atomically(source, path(name));
}

void RunRecord::set_status(const std::string& status, const std::string& reason, std::uint64_t steps,
                           std::int64_t checkpoint_step, std::int64_t metrics_bytes) const {
  Json json = {{"status", status}, {"reason", reason}, {"steps", steps}};
  if (checkpoint_step >= 0) json["checkpoint_step"] = checkpoint_step;
  if (metrics_bytes >= 0) json["metrics_bytes"] = metrics_bytes;
  json["pid"] = static_cast<std::int64_t>(::getpid());
  json["host"] = this_host();
  json["updated"] = utc_now();
  write_text("status.json", json_text(json));
}

RunStatus RunRecord::read_status() const { return read_run_status(folder_); }

RunStatus read_run_status(const fs::path& folder) {
  RunStatus s;
  const fs::path file = folder / "status.json";
  if (!fs::exists(file)) return s;
  const Json json = read_json_file(file);
  try {
    s.status = json.at("status").get<std::string>();
    s.reason = json.value("reason", "");
    s.steps = json.value("steps", std::uint64_t{0});
    s.checkpoint_step = json.value("checkpoint_step", std::int64_t{-1});
    s.metrics_bytes = json.value("metrics_bytes", std::int64_t{-1});
    s.pid = json.value("pid", std::int64_t{-1});
    s.host = json.value("host", "");
    s.updated = json.value("updated", "");
  } catch (const Json::exception& e) {
    throw std::runtime_error(file.string() + ": not a run status: " + e.what());
  }
  return s;
}

MetricsWriter::MetricsWriter(const fs::path& file, bool append)
    : out_(file, append ? std::ios::app : std::ios::trunc), file_(file) {
  if (!out_) throw std::runtime_error(file.string() + ": cannot write metrics");
  if (!append) out_ << "step,demon,metric,value\n";
}

MetricsWriter::MetricsWriter(const fs::path& file, std::uint64_t bytes) : file_(file) {
  cut_back(file, bytes);
  out_.open(file, std::ios::app);
  if (!out_) throw std::runtime_error(file.string() + ": cannot write metrics");
}

void MetricsWriter::check() {
  if (!out_) throw write_error(file_, errno);
}

std::uint64_t MetricsWriter::bytes() {
  flush();
  return fs::file_size(file_);
}

void MetricsWriter::demon_rows(const Horde& horde, const std::vector<std::string>& wanted, const std::string& prefix) {
  const auto& demons = horde.model().demons();
  for (std::size_t d = 0; d < demons.size(); ++d) {
    const DemonReport& r = horde.report(static_cast<Index>(d));
    const std::string name = prefix + demons[d].decl.name;
    for (const auto& m : wanted) {
      if (m == "prediction") row(horde.steps(), name, "prediction", r.prediction);
      else if (m == "td_error") row(horde.steps(), name, "td_error", r.delta);
      else if (m == "ude") row(horde.steps(), name, "ude", r.ude);
      else if (m == "rupee") row(horde.steps(), name, "rupee", r.rupee);
    }
  }
  check();
}

void MetricsWriter::row(std::uint64_t step, const std::string& demon, const char* metric, double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", value);
  out_ << step << ',' << demon << ',' << metric << ',' << buf << '\n';
}

}  // namespace horde
