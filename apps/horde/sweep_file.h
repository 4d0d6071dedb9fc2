// Sweep files: a YAML file (read by the dsl loader, so every error has its file:line:col):
//   base: ../examples/mountain_car.yaml          # the base config, relative to this file
//   overrides: [run.episodes=40]                 # every cell (optional)
//   variants: {base: [], no_trace: [demons.drive.answer.lambda=0]}   # name -> overrides (optional)
//     or name -> {config: ../soccer/off_pac_5v5.yaml, overrides: [...]}: a config of its own
//     (base: may then be left out, when every variant names one and there are no parameters)
//   parameters: {demons.drive.answer.lambda: [0, 0.4, 0.8]}          # one variant per combination (optional)
//   expand: grid                                 # or zip: how the parameter lists combine
//   seeds: [1, 2, 3]                             # or 'range(1,6)'
//   metrics: {mean_episode_steps_last_tenth: lower}                  # summary.json path -> lower|higher
//   baseline: base                               # the variant tested against (default: the first)
// Named variants come first, then the parameter combinations (named `lambda=0.4`).
#pragma once

#include <optional>
#include <string>

#include "apps/horde/sweep_plan.h"

namespace horde {

// Reads the sweep file at `path`; nullopt with every problem in `diagnostics`. The plan is
// not yet validated against the base config (validate_plan).
std::optional<SweepPlan> load_sweep_file(const std::string& path, Diagnostics& diagnostics);

// True when the YAML file at `path` looks like a sweep file (a top-level `base:` or `variants:` key).
bool is_sweep_file(const std::string& path);

}  // namespace horde
