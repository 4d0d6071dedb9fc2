#include "apps/horde/run_files.h"

#include <unistd.h>

#include <filesystem>
#include <sstream>

#include "apps/horde/build_info.h"
#include "apps/horde/json_writer.h"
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

void write_meta(const RunRecord& record, const CommandLine& c, const LoadedHorde& loaded, const std::string& yaml,
                const RunSettings& run) {
  const std::size_t threads = run.threads;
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

}  // namespace

void write_run_inputs(const RunRecord& record, const CommandLine& c, const LoadedHorde& loaded, const std::string& yaml,
                      const RunSettings& run) {
  record.set_status("running", "", 0);
  record.write_text("config.yaml", yaml);
  std::string overrides;
  for (const auto& o : c.overrides) overrides += o + "\n";
  record.write_text("overrides.txt", overrides);
  copy_files(record, loaded);
  write_meta(record, c, loaded, yaml, run);
}

}  // namespace horde
