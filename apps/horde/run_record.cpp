#include "apps/horde/run_record.h"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <sstream>
#include <stdexcept>

#include "apps/horde/csv_log.h"
#include "apps/horde/json_writer.h"
#include "core/horde/horde.h"

namespace horde {
namespace fs = std::filesystem;

std::string utc_timestamp() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H-%M-%SZ", &tm);
  return buf;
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

RunRecord RunRecord::reopen(const std::string& folder) {
  if (!fs::is_directory(folder)) throw std::runtime_error(folder + ": no such run folder to resume");
  RunRecord record{fs::path(folder)};
  if (record.status() == "done") throw std::runtime_error(folder + ": the run is done; there is nothing to resume");
  if (!fs::exists(record.checkpoint_file()))
    throw std::runtime_error(folder + ": no checkpoint to resume from (" + record.checkpoint_file().string() +
                             " is missing: the run needs run.checkpoint_every > 0)");
  return record;
}

RunRecord RunRecord::open_finished(const std::string& folder) {
  if (!fs::is_directory(folder)) throw std::runtime_error(folder + ": no such run folder");
  RunRecord record{fs::path(folder)};
  if (!fs::exists(record.checkpoint_file()))
    throw std::runtime_error(folder + ": no learned weights to evaluate (" + record.checkpoint_file().string() +
                             " is missing: the run needs run.checkpoint_every > 0)");
  return record;
}

std::string RunRecord::read_text(const std::string& name) const {
  std::ifstream in(path(name), std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void RunRecord::write_text(const std::string& name, const std::string& text) const {
  const fs::path target = path(name);
  const fs::path temp = target.string() + ".tmp";
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) throw std::runtime_error(temp.string() + ": cannot write");
  }
  fs::rename(temp, target);
}

void RunRecord::copy_in(const std::string& source, const std::string& name) const {
  const fs::path target = path(name);
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  fs::copy_file(source, target, fs::copy_options::overwrite_existing, ec);
  if (ec) throw std::runtime_error(source + ": cannot copy into the run folder: " + ec.message());
}

void RunRecord::set_status(const std::string& status, const std::string& reason, std::uint64_t steps,
                           std::int64_t checkpoint_step) const {
  std::ostringstream text;
  JsonWriter json(text);
  json.begin_object().field("status", status).field("reason", reason).field("steps", steps);
  if (checkpoint_step >= 0) json.field("checkpoint_step", static_cast<std::uint64_t>(checkpoint_step));
  json.end_object();
  write_text("status.json", text.str());
}

std::string RunRecord::status() const {
  std::ifstream in(path("status.json"));
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto key = all.find("\"status\": \"");
  if (key == std::string::npos) return "";
  const auto start = key + 11;
  return all.substr(start, all.find('"', start) - start);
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

std::uint64_t MetricsWriter::bytes() {
  out_.flush();
  if (!out_) throw std::runtime_error(file_.string() + ": cannot write metrics (disk full?)");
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
}

void MetricsWriter::row(std::uint64_t step, const std::string& demon, const char* metric, double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", value);
  out_ << step << ',' << demon << ',' << metric << ',' << buf << '\n';
}

}  // namespace horde
