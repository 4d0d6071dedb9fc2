// The front door of the config language: a config file plus command-line overrides in,
// a resolved and validated spec out, with every error found and the list of files used.
//   compose (include:) → overrides → templates (use:) → schema validation and defaults
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "dsl/config_limits.h"
#include "dsl/diagnostics.h"
#include "dsl/lua/lua_state.h"
#include "dsl/registries.h"
#include "dsl/spec.h"

namespace horde {

// What a load is checked against and how Lua is limited.
struct LoadOptions {
  Registries registries;    // what types and parameters exist (default: shape only)
  LuaLimits lua_limits;     // instructions, memory, time and interrupt of Lua code
  ConfigLimits config_limits;  // bytes and values of each config file
};

// The result of a load.
struct LoadedConfig {
  Spec spec;                       // the resolved config (complete when ok())
  Diagnostics diagnostics;         // every error and warning, in the order found
  std::vector<std::string> files;  // every file read (YAML, Lua configs, Lua function files), for the run record
  std::shared_ptr<LuaState> lua;   // the state holding the config's Lua functions (null when there are none)

  bool ok() const { return !diagnostics.has_errors(); }
};

// Loads the config at `path` (YAML, or Lua if it ends in .lua) with `overrides`
// ("key=value", "+key=value", "++key=value", "~key").
LoadedConfig load_config(const std::string& path, const std::vector<std::string>& overrides,
                         const LoadOptions& options = {});

// The same for a config given as text; `path` names it in messages and locates its includes
// (nothing is read at `path` itself).
LoadedConfig load_config_text(std::string_view text, const std::string& path, const std::vector<std::string>& overrides,
                              const LoadOptions& options = {});

// Parses `overrides` and applies them to a composed tree (before template expansion, so
// `templates.NAME.key=value` changes a whole family); errors go to `diagnostics`. For
// `key=value`, a key counts as existing when the demon inherits it from a template or, given
// `registries`, when the schema fills it in by default (`run.seed=3` with no `run:` section).
void apply_overrides(Spec& composed, const std::vector<std::string>& overrides, Diagnostics& diagnostics,
                     const Registries* registries = nullptr);

}  // namespace horde
