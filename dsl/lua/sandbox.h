// The Lua sandbox of Horde configs: only the safe base functions and the string, table,
// math and utf8 libraries. os, io, debug, package, require, dofile, loadfile and
// collectgarbage are replaced by stubs that fail with a clear message; load accepts text
// only; math.randomseed needs an explicit seed and pairs() visits keys in a fixed order
// (numbers, then strings, sorted), so that a config generates the same demons every run.
// Nothing can run outside the instruction budget: setmetatable refuses __gc finalisers,
// xpcall runs its handler as ordinary code, and the C functions that could run unbounded
// charge their work to the budget (dsl/lua/bounded_library.h).
#pragma once

struct lua_State;

namespace horde {

// Opens the sandboxed libraries into the globals of a fresh state made by LuaState (the
// charged functions find their budget through LuaState::of).
void open_sandbox(lua_State* state);

}  // namespace horde
