// Loading a config for the `horde` commands: load_config with the standard registries
// (and the environment's signal names, so that signal references are checked), then, when
// asked, compile_horde.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "dsl/compile_horde.h"
#include "dsl/load_config.h"

namespace horde {

struct LoadedHorde {
  LoadedConfig config;    // the resolved spec, diagnostics and files read
  CompiledHorde compiled; // set when compile was asked for and loading succeeded
  bool ok() const { return config.ok(); }  // compile errors are added to config.diagnostics
};

// Loads (and with `compile`, compiles) `path` with `overrides`.
LoadedHorde load_horde(const std::string& path, const std::vector<std::string>& overrides, bool compile);
// The same for a config given as text; `path` names it in messages and locates its includes.
LoadedHorde load_horde_text(std::string_view text, const std::string& path, const std::vector<std::string>& overrides,
                            bool compile);

// The config's name for run folders: the file name without its extension.
std::string config_name(const std::string& path);

}  // namespace horde
