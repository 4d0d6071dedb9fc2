// Compiling a resolved, validated config into a runtime Horde: the environment built from
// its registry entry, every function slot turned into a signal (constants, signal names,
// built-ins, Lua functions; identical slots share one signal, so each is computed once per
// step), the feature maps and policies built, the demons resolved into an immutable
// HordeModel (which groups them into banks). Problems are reported at the config location
// that caused them, all of them, as FILE:LINE:COL: error: PATH: MESSAGE.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/environments/environment.h"
#include "core/horde/model.h"
#include "dsl/diagnostics.h"
#include "dsl/spec.h"

namespace horde {

class LuaState;
class LuaSignalView;

// The `run:` section.
struct RunSettings {
  std::uint64_t steps = 0;             // step limit (0: none)
  std::uint64_t episodes = 0;          // episode limit (0: none)
  std::uint64_t seed = 0;              // the run seed
  std::size_t threads = 1;             // learning threads
  std::uint64_t log_interval = 1000;   // steps between metric rows
  std::vector<std::string> metrics;    // prediction, td_error, rupee, ude
  bool log_means = false;              // also each metric's mean over the log interval
  bool record_trajectory = false;      // write experience.hxp
  std::string runs_folder = "runs";    // where run folders go
  double heartbeat_seconds = 10;       // between two rewrites of status.json while running
  std::uint64_t checkpoint_every = 0;  // steps between checkpoints (0: none)
  std::string compare_with = "none";   // soccer_roles: the baseline played on the same game seeds
  std::uint64_t bin_games = 20;        // soccer_roles: games per bin of the summary
  bool plot = false;                   // write learning_curve.png at the end
};

struct CompiledHorde {
  std::unique_ptr<Environment> environment;
  std::unique_ptr<HordeModel> model;  // refers to nothing in this struct: may outlive it
  RunSettings run;
  std::shared_ptr<LuaState> lua;               // keeps the config's Lua functions alive
  std::shared_ptr<const LuaSignalView> view;   // the `s` every Lua function reads
  std::size_t derived_signals = 0;             // signals the slots compiled to
  // True when it compiled: a model, or no demons for an environment that plays without them.
  bool ok() const { return model != nullptr || (environment && environment->plays_without_demons() && no_demons); }
  bool no_demons = false;                      // the config declares no demon (then model is null)
};

// Compiles `config` (the spec of a successful load_config); on failure returns an empty
// result with the errors in `diagnostics`. `lua` is the load's Lua state (may be null).
CompiledHorde compile_horde(const Spec& config, std::shared_ptr<LuaState> lua, Diagnostics& diagnostics);

// The environment of a config alone (for signal-name checks and `horde check`); null with
// an error in `diagnostics` when it cannot be built.
std::unique_ptr<Environment> build_environment(const Spec& environment, const KeyPath& path,
                                               Diagnostics& diagnostics);

// The RunSettings of a `run:` section (validated, defaults filled).
RunSettings read_run_settings(const Spec& run);

}  // namespace horde
