#include "apps/horde/recorded_config.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "dsl/canonical_yaml.h"

namespace horde {

namespace {

// A string field of a JSON object written by JsonWriter ("" when absent).
std::string json_string(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\": \"");
  if (at == std::string::npos) return "";
  std::string out;
  for (std::size_t k = at + key.size() + 5; k < json.size() && json[k] != '"'; ++k) {
    if (json[k] == '\\' && k + 1 < json.size()) ++k;
    out += json[k];
  }
  return out;
}

}  // namespace

// The config a resumed run continues with: the folder's config.yaml itself when it loads on
// its own, else (Lua functions cannot be printed back) the recorded config and overrides,
// which must still resolve to exactly config.yaml, with every file unchanged since the run
// began (the copies in the folder are the reference).
LoadedHorde load_recorded_config(const RunRecord& record, const std::string& yaml) {
  LoadedHorde loaded = load_horde(record.path("config.yaml").string(), {}, true);
  if (!loaded.ok()) {
    const std::string meta = record.read_text("meta.json");
    const std::string original = json_string(meta, "config");
    std::vector<std::string> overrides;
    std::istringstream lines(record.read_text("overrides.txt"));
    for (std::string line; std::getline(lines, line);)
      if (!line.empty()) overrides.push_back(line);
    if (original.empty()) throw std::runtime_error(record.path("meta.json").string() + ": no \"config\" recorded");
    loaded = load_horde(original, overrides, true);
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
  if (print_yaml(loaded.config.spec) != yaml)
    throw std::runtime_error(record.path("config.yaml").string() +
                             ": the recorded config no longer resolves to it (was a registry or default changed?); "
                             "cannot resume");
  return loaded;
}

}  // namespace horde
