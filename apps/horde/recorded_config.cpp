#include "apps/horde/recorded_config.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "apps/horde/json_file.h"
#include "core/rng.h"
#include "dsl/canonical_yaml.h"
#include "dsl/lua/lua_function.h"

namespace horde {


// The config a resumed run continues with: the folder's config.yaml itself when it loads on
// its own, else (Lua functions cannot be printed back) the recorded config and overrides,
// which must still resolve to exactly config.yaml, with every file unchanged since the run
// began (the copies in the folder are the reference).
namespace {

// Every Lua function below `node` that was written `{file: F.lua, function: f}` written again
// with F.lua named by its copy, lua/F.lua (the copy keeps the file name; see run_files.cpp).
void point_at_copies(Spec& node) {
  if (node.is_list()) {
    for (Spec& item : node.items()) point_at_copies(item);
  } else if (node.is_map()) {
    for (Spec::Entry& e : node.entries()) point_at_copies(e.value);
  } else if (node.is_function() && node.as_function()->form == LuaFunction::Form::file_function) {
    const std::string copy = "lua/" + std::filesystem::path(node.as_function()->file).filename().string();
    const std::string name = node.as_function()->name;
    const SourceLocation where = node.location();
    node = Spec::map({}, where);
    node.set("file", Spec::string(copy, where), where);
    node.set("function", Spec::string(name, where), where);
  }
}

// overrides.txt, one override a line.
std::vector<std::string> recorded_overrides(const RunRecord& record) {
  std::vector<std::string> overrides;
  std::istringstream lines(record.read_text("overrides.txt"));
  for (std::string line; std::getline(lines, line);)
    if (!line.empty()) overrides.push_back(line);
  return overrides;
}

// The config file the run began with (meta.json's "config").
std::string original_config(const RunRecord& record) {
  const std::string original = read_json_file(record.path("meta.json")).value("config", "");
  if (original.empty()) throw std::runtime_error(record.path("meta.json").string() + ": no \"config\" recorded");
  return original;
}

}  // namespace

std::string recorded_yaml(const Spec& spec) {
  Spec copy = spec;
  point_at_copies(copy);
  return print_yaml(copy);
}

LoadedHorde load_recorded_config(const RunRecord& record, const std::string& yaml) {
  LoadedHorde loaded = load_horde(record.path("config.yaml").string(), {}, true);
  if (!loaded.ok()) {
    const std::string original = original_config(record);
    loaded = load_horde(original, recorded_overrides(record), true);
    if (!loaded.ok()) {
      std::cerr << loaded.config.diagnostics.report();
      throw std::runtime_error(original + ": the recorded config no longer loads; cannot resume");
    }
    for (const auto& f : loaded.config.files) {
      const std::filesystem::path p(f);
      const std::string copy = (p.extension() == ".lua" ? "lua/" : "config/") + p.filename().string();
      std::ifstream in(f, std::ios::binary);
      const std::string now((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      if (now != record.read_text(copy))
        throw std::runtime_error(f + ": changed since the run began (it differs from " + record.path(copy).string() +
                                 "); cannot resume");
    }
  }
  if (recorded_yaml(loaded.config.spec) != yaml)
    throw std::runtime_error(record.path("config.yaml").string() +
                             ": the recorded config no longer resolves to it (was a registry or default changed?); "
                             "cannot resume");
  return loaded;
}

ResumedConfig load_resumed_config(const RunRecord& record, const std::vector<std::string>& extension) {
  ResumedConfig r;
  const std::string recorded = record.read_text("config.yaml");
  if (recorded.empty()) throw std::runtime_error(record.path("config.yaml").string() + ": missing; cannot resume");
  r.checkpoint_hash = hash_name(recorded);
  r.loaded = load_recorded_config(record, recorded);
  r.yaml = recorded;
  r.extension = extension;
  if (extension.empty()) return r;
  // The recorded config loaded again with the extension on top, the same way it loaded above.
  LoadedHorde longer = load_horde(record.path("config.yaml").string(), extension, true);
  if (!longer.config.ok() || !longer.ok()) {
    std::vector<std::string> overrides = recorded_overrides(record);
    overrides.insert(overrides.end(), extension.begin(), extension.end());
    longer = load_horde(original_config(record), overrides, true);
  }
  if (!longer.ok()) {
    std::cerr << longer.config.diagnostics.report();
    throw std::runtime_error(record.folder().string() + ": the extension does not apply; cannot resume");
  }
  r.yaml = recorded_yaml(longer.config.spec);
  r.loaded = std::move(longer);
  return r;
}

void record_extension(const RunRecord& record, const ResumedConfig& config) {
  if (config.extension.empty()) return;
  std::string overrides = record.read_text("overrides.txt");
  for (const std::string& o : config.extension) overrides += o + "\n";
  record.write_text("overrides.txt", overrides);
  record.write_text("config.yaml", config.yaml);
}

}  // namespace horde
