// The config a run folder recorded, loaded again (for --resume and `horde evaluate`): the
// folder's config.yaml itself when it loads on its own, else the original config with the
// recorded overrides, checked to resolve to exactly config.yaml with every file unchanged.
#pragma once

#include <string>

#include "apps/horde/load_horde.h"
#include "apps/horde/run_record.h"

namespace horde {

// Loads and compiles what `record` ran; `yaml` is its config.yaml. std::runtime_error naming
// the file when the recorded config no longer loads or no longer resolves to `yaml`.
LoadedHorde load_recorded_config(const RunRecord& record, const std::string& yaml);

}  // namespace horde
