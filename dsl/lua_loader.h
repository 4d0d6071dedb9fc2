// Lua config → spec: a `.lua` config is a sandboxed chunk that returns the same structure
// a YAML config holds. Tables with keys 1..n become lists, tables with string keys maps
// (keys sorted, since Lua tables have no order), functions Lua-function values. Values are
// located at the file:line recorded by `horde.demon{...}` / `horde.table{...}` when the
// table (or an enclosing one) went through a helper, else at the file.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "dsl/config_limits.h"
#include "dsl/diagnostics.h"
#include "dsl/lua/lua_context.h"
#include "dsl/spec.h"

namespace horde {

// Reads and runs the Lua config at `path`; nullopt (errors reported) on failure. A file or
// a result beyond `limits` is a located error.
std::optional<Spec> load_lua_file(const std::string& path, LuaContext& lua, Diagnostics& diagnostics,
                                  const ConfigLimits& limits = {});

// Runs Lua config text; `file` names it in locations and messages.
std::optional<Spec> load_lua_text(std::string_view code, const std::string& file, LuaContext& lua,
                                  Diagnostics& diagnostics, const ConfigLimits& limits = {});

}  // namespace horde
