// Calling into Lua safely: compiling text chunks and calling functions under a message
// handler that adds a traceback, with the budget and memory cap turned into clear messages.
// A failure carries Lua's file:line, the message and the traceback, and is reported as a
// diagnostic at that file:line.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "dsl/diagnostics.h"
#include "dsl/lua/lua_state.h"

namespace horde {

// What went wrong in Lua.
struct LuaFailure {
  enum class Kind { syntax, runtime, budget, memory };
  Kind kind = Kind::runtime;
  std::string message;      // without Lua's "file:line: " prefix
  SourceLocation location;  // the file:line Lua named (origin lua), or unknown
  std::string traceback;    // Lua's "stack traceback:" lines, "" when there is none
};

// Compiles `code` (text only, never binary chunks) as a function on top of the stack.
// `chunk_name` is how Lua names it in messages: "@path" for a file, "=text" otherwise.
std::optional<LuaFailure> load_chunk(LuaState& lua, std::string_view code, const std::string& chunk_name);

// Calls the function below `arguments` values on the stack, with a fresh instruction budget
// and a traceback handler; on success leaves `results` values, on failure leaves nothing.
std::optional<LuaFailure> protected_call(LuaState& lua, int arguments, int results);

// Calls the C function `function` with the `arguments` values on top of the stack, as
// protected_call does: for C code that may run metamethods (__index, __len), which must
// never run unprotected.
std::optional<LuaFailure> protected_c_call(LuaState& lua, int (*function)(lua_State*), int arguments, int results);

// Reports a failure at its Lua location (or `fallback` when Lua named none) as
// "Lua syntax error: ...", "Lua error: ...", "instruction budget of N exceeded" or
// "memory cap of N MiB exceeded", with the traceback as a note.
Diagnostic& report_lua_failure(const LuaFailure& failure, const SourceLocation& fallback, const KeyPath& path,
                               Diagnostics& diagnostics);

}  // namespace horde
