// The Lua side of one config load: a single sandboxed state, shared by Lua configs, inline
// `{lua: ...}` functions and `{file: f.lua, function: name}` references, so that every Lua
// function of a config lives in one state the runtime can batch. Each chunk runs in its own
// environment (globals it sets stay private; reads fall through to the sandbox globals), and
// each Lua file is run once per load.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "dsl/diagnostics.h"
#include "dsl/lua/lua_state.h"
#include "dsl/spec.h"

namespace horde {

class LuaContext {
 public:
  explicit LuaContext(LuaLimits limits = {});

  // The shared state, created (sandboxed, with the `horde` helpers) on first use.
  const std::shared_ptr<LuaState>& state();
  // True once the state exists.
  bool started() const { return state_ != nullptr; }
  const LuaLimits& limits() const { return limits_; }

  // Runs `code` read from `file` in a fresh environment. On success pushes its first result
  // and returns true; on failure reports the Lua error (file:line, traceback) and returns false.
  bool run_file_chunk(std::string_view code, const std::string& file, Diagnostics& diagnostics);

  // Wraps the Lua function at stack `index` as a closure value (located where Lua defined
  // it, or at `fallback` for C functions).
  Spec::FunctionPtr make_closure(int index, const SourceLocation& fallback);

  // Compiles an inline expression such as "function(s) return s.x end" written at `where`;
  // syntax or runtime errors and non-function results are reported there. Null on failure.
  Spec::FunctionPtr compile_inline(const std::string& source, const SourceLocation& where, const KeyPath& path,
                                   Diagnostics& diagnostics);

  // The function `name` of the Lua file at `path` (its returned table, else its globals);
  // `shown_path` is what printing writes. Errors are reported at `where`. Null on failure.
  Spec::FunctionPtr file_function(const std::string& path, const std::string& shown_path, const std::string& name,
                                  const SourceLocation& where, const KeyPath& path_in_config,
                                  Diagnostics& diagnostics);

  // Lua files read so far (configs and function files), in first-read order.
  const std::vector<std::string>& files() const { return files_; }
  // Records a Lua file as used (the Lua config loader calls this).
  void add_file(const std::string& path);

 private:
  // A closure value for the function at `index`, still to be specialised by the caller.
  std::shared_ptr<LuaFunction> bind_function(int index, const SourceLocation& fallback);
  void push_fresh_environment();  // {} with metatable {__index = sandbox globals}
  int load_module(const std::string& path, const SourceLocation& where, const KeyPath& path_in_config,
                  Diagnostics& diagnostics);  // registry ref of {result, env}, or LUA_REFNIL on failure

  LuaLimits limits_;
  std::shared_ptr<LuaState> state_;
  std::map<std::string, int> modules_;  // Lua function file -> load_module result
  std::vector<std::string> files_;
};

}  // namespace horde
