// The config a run folder recorded, loaded again (for --resume and `horde evaluate`): the
// folder's config.yaml itself when it loads on its own, else the original config with the
// recorded overrides, checked to resolve to exactly config.yaml with every file unchanged.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "apps/horde/load_horde.h"
#include "apps/horde/run_record.h"

namespace horde {

// The config.yaml a run folder records for `spec`: its canonical YAML, with every Lua file a
// function slot names (`{file: F.lua, function: f}`) pointing at the folder's copy, lua/F.lua,
// so that the recorded config.yaml runs as is from anywhere. Its hash is the run's config hash.
std::string recorded_yaml(const Spec& spec);

// Loads and compiles what `record` ran; `yaml` is its config.yaml. std::runtime_error naming
// the file when the recorded config no longer loads or no longer resolves to `yaml`.
LoadedHorde load_recorded_config(const RunRecord& record, const std::string& yaml);

// The config of a resumed run: the one its checkpoint was written with, and the one it goes on
// with (the same, unless `run --resume DIR run.steps=N` extends it).
struct ResumedConfig {
  LoadedHorde loaded;                  // what the run goes on with
  std::uint64_t checkpoint_hash = 0;   // of config.yaml as recorded: the checkpoint must carry it
  std::string yaml;                    // the resolved config the run goes on with
  std::vector<std::string> extension;  // the overrides that lengthen it (empty: a plain resume)
};

// What `record` ran (load_recorded_config), then `extension` applied (overrides extends_run()
// accepts); std::runtime_error as load_recorded_config, or with the diagnostics of a bad extension.
ResumedConfig load_resumed_config(const RunRecord& record, const std::vector<std::string>& extension);

// Records an extension once the checkpoint has been read: config.yaml becomes the extended
// config and overrides.txt gains the extension's overrides (so that a config with Lua
// functions, which is reloaded from the original and overrides.txt, resolves to it too).
void record_extension(const RunRecord& record, const ResumedConfig& config);

}  // namespace horde
