// A Lua function held by a spec: the code behind a signal, cumulant, γ, λ, interest or
// policy written in Lua. It keeps its lua_State alive (shared) and lives in the state's
// registry, so the runtime can call it later; it also records what printing needs
// (the inline source, or the file and function name) and where it was defined.
#pragma once

#include <memory>
#include <string>

#include "dsl/lua/lua_state.h"
#include "dsl/source_location.h"

struct lua_State;

namespace horde {

struct LuaFunction {
  // How the function was written.
  enum class Form {
    inline_source,  // YAML `{lua: "function(s) ... end"}`
    file_function,  // YAML `{file: f.lua, function: name}`
    closure,        // a function value inside a Lua config
  };

  LuaFunction() = default;
  ~LuaFunction();  // releases the registry reference
  LuaFunction(const LuaFunction&) = delete;
  LuaFunction& operator=(const LuaFunction&) = delete;

  // Pushes the function onto the stack of its state (or of a thread of that state).
  void push(lua_State* state) const;

  Form form = Form::closure;
  std::shared_ptr<LuaState> state;  // keeps the lua_State, and so the function, alive
  int ref = -2;                     // registry reference (LUA_NOREF until bound)
  std::string source;               // inline_source: the expression as written
  std::string file;                 // file_function: the Lua file, relative to the root config's folder
  std::string name;                 // file_function: the function's name in that file
  SourceLocation defined_at;        // where its code is: Lua's short_src and linedefined
  std::string identity;             // functions with equal identities are the same (evaluated once per step)
};

}  // namespace horde
