#include "apps/horde/run_files.h"

#include <unistd.h>

#include <sys/utsname.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "apps/horde/build_info.h"
#include "apps/horde/json_file.h"
#include "apps/horde/sweep_folder.h"
#include "core/real.h"
#include "core/rng.h"

namespace horde {

std::string hex(std::uint64_t x) {
  std::ostringstream out;
  out << std::hex << x;
  return out.str();
}

namespace {

std::string host_name() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

// The first line of `file` that starts with `key`, after it and its separator ("" when none).
std::string line_value(const char* file, const std::string& key, char separator) {
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(key, 0) != 0) continue;
    const auto at = line.find(separator);
    if (at == std::string::npos) continue;
    std::string v = line.substr(at + 1);
    while (!v.empty() && (v.front() == ' ' || v.front() == '\t' || v.front() == '"')) v.erase(v.begin());
    while (!v.empty() && (v.back() == ' ' || v.back() == '"')) v.pop_back();
    return v;
  }
  return "";
}

std::string cpu_model() {
  const std::string m = line_value("/proc/cpuinfo", "model name", ':');
  return m.empty() ? "unknown" : m;
}

// The distribution's name (os-release) and the kernel's release.
std::string os_description() {
  std::string os = line_value("/etc/os-release", "PRETTY_NAME", '=');
  utsname u{};
  if (uname(&u) == 0) os += (os.empty() ? "" : ", ") + std::string(u.sysname) + " " + u.release + " " + u.machine;
  return os.empty() ? "unknown" : os;
}

void write_meta(const RunRecord& record, const CommandLine& c, const LoadedHorde& loaded, const std::string& yaml,
                const RunSettings& run) {
  Json json = {{"config", c.positional[0]},
               {"config_hash", hex(hash_name(yaml))},
               {"command_line", quoted_command(c.args)},
               {"version", build_version()},
               {"git_commit", build_commit()},
               {"git_dirty", build_dirty()},
               {"seed", run.seed},
               {"threads", run.threads},
               {"host", host_name()},
               {"cpu", cpu_model()},
               {"cores", std::thread::hardware_concurrency()},
               {"os", os_description()},
               {"compiler", build_compiler()},
               {"build_type", build_type()},
               {"real", sizeof(Real) == 4 ? "float32" : "float64"},
               {"overrides", c.overrides},
               {"files", loaded.config.files},
               {"start_time", utc_now()}};
  record.write_text("meta.json", json_text(json));
}

// Copies the config's files (the Lua ones under lua/, the others under config/).
void copy_files(const RunRecord& record, const LoadedHorde& loaded) {
  for (const auto& f : loaded.config.files) {
    const std::filesystem::path p(f);
    const bool lua = p.extension() == ".lua";
    record.copy_in(f, (lua ? "lua/" : "config/") + p.filename().string());
  }
}

}  // namespace

void write_run_inputs(const RunRecord& record, const CommandLine& c, const LoadedHorde& loaded, const std::string& yaml,
                      const RunSettings& run) {
  record.set_status("running", "", 0);
  try {
    record.write_text("config.yaml", yaml);
    std::string overrides;
    for (const auto& o : c.overrides) overrides += o + "\n";
    record.write_text("overrides.txt", overrides);
    copy_files(record, loaded);
    write_meta(record, c, loaded, yaml, run);
  } catch (const std::exception& e) {
    // The folder says why it holds no run (if even that can be written; the error goes on).
    try {
      record.set_status("failed", std::string("recording the run's inputs: ") + e.what(), 0);
    } catch (const std::exception&) {
    }
    throw;
  }
}

}  // namespace horde

namespace horde {

void finish_meta(const RunRecord& record, const std::string& status) {
  Json json = read_json_file(record.path("meta.json"));
  json["end_time"] = utc_now();
  json["end_status"] = status;
  record.write_text("meta.json", json_text(json));
}

}  // namespace horde
