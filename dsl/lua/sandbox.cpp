#include "dsl/lua/sandbox.h"

#include <lua.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string_view>
#include <vector>

#include "dsl/lua/bounded_library.h"
#include "dsl/lua/lua_state.h"

namespace horde {
namespace {

constexpr const char* kAllowed =
    "the Horde Lua sandbox allows only the string, table, math and utf8 libraries and the safe base functions";

// __index of a stub library: `os.time` fails with "'os.time' is not available ...".
int unavailable_member(lua_State* state) {
  const char* library = lua_tostring(state, lua_upvalueindex(1));
  const char* member = luaL_optstring(state, 2, "?");
  return luaL_error(state, "'%s.%s' is not available: %s", library, member, kAllowed);
}

// A stub global function: `require(...)` fails with "'require' is not available ...".
int unavailable_function(lua_State* state) {
  return luaL_error(state, "'%s' is not available: %s", lua_tostring(state, lua_upvalueindex(1)), kAllowed);
}

void stub_library(lua_State* state, const char* name) {
  lua_newtable(state);
  lua_newtable(state);
  lua_pushstring(state, name);
  lua_pushcclosure(state, unavailable_member, 1);
  lua_setfield(state, -2, "__index");
  lua_setmetatable(state, -2);
  lua_setglobal(state, name);
}

void stub_function(lua_State* state, const char* name) {
  lua_pushstring(state, name);
  lua_pushcclosure(state, unavailable_function, 1);
  lua_setglobal(state, name);
}

// load(chunk [, chunkname [, mode [, env]]]) for strings only, always in text mode.
int load_text(lua_State* state) {
  size_t size = 0;
  const char* code = lua_tolstring(state, 1, &size);
  if (!code || lua_type(state, 1) != LUA_TSTRING) {
    return luaL_error(state, "load: only strings of Lua source can be loaded in the Horde sandbox");
  }
  const char* name = luaL_optstring(state, 2, "=(load)");
  const bool has_env = !lua_isnone(state, 4);
  if (luaL_loadbufferx(state, code, size, name, "t") != LUA_OK) {
    lua_pushnil(state);
    lua_insert(state, -2);
    return 2;  // nil, message (as the standard load)
  }
  if (has_env) {
    lua_pushvalue(state, 4);
    if (!lua_setupvalue(state, -2, 1)) lua_pop(state, 1);
  }
  return 1;
}

// math.randomseed(x [, y]): an explicit seed only (no argument would seed from the clock).
int randomseed_explicit(lua_State* state) {
  if (lua_gettop(state) == 0) {
    return luaL_error(state, "math.randomseed needs an explicit seed in Horde configs (runs must be reproducible)");
  }
  lua_pushvalue(state, lua_upvalueindex(1));
  lua_insert(state, 1);
  lua_call(state, lua_gettop(state) - 1, LUA_MULTRET);
  return lua_gettop(state);
}

// print(...) to stderr, so that a config's output never mixes with printed configs.
int print_to_stderr(lua_State* state) {
  const int count = lua_gettop(state);
  for (int i = 1; i <= count; ++i) {
    size_t size = 0;
    const char* text = luaL_tolstring(state, i, &size);
    if (i > 1) std::fputc('\t', stderr);
    std::fwrite(text, 1, size, stderr);
    lua_pop(state, 1);
  }
  std::fputc('\n', stderr);
  return 0;
}

// setmetatable(t, mt) without finalisers: Lua runs __gc with the count hook off (at any
// allocation, even outside a call from C), so a finaliser could loop forever.
int setmetatable_without_gc(lua_State* state) {
  if (lua_istable(state, 2) && lua_getfield(state, 2, "__gc") != LUA_TNIL) {
    return luaL_error(state, "__gc finalisers are not available in the Horde sandbox (they would run outside the "
                             "instruction budget)");
  }
  lua_settop(state, 2);
  lua_pushvalue(state, lua_upvalueindex(1));
  lua_insert(state, 1);
  lua_call(state, 2, 1);
  return 1;
}

// xpcall(f, handler, ...): as pcall, then the handler on the error value. Lua would run a
// message handler during the error, with the count hook off after a budget error, so a
// looping handler could hang; here it runs as ordinary code (the sandbox has no debug
// library, so a handler cannot tell the difference). A stopped budget is never handled.
int xpcall_after_unwinding(lua_State* state) {
  const int count = lua_gettop(state);
  luaL_checktype(state, 2, LUA_TFUNCTION);
  lua_pushvalue(state, 1);
  for (int i = 3; i <= count; ++i) lua_pushvalue(state, i);
  const int status = lua_pcall(state, count - 2 < 0 ? 0 : count - 2, LUA_MULTRET, 0);
  if (status == LUA_OK) {
    lua_pushboolean(state, 1);
    lua_insert(state, count + 1);
    return lua_gettop(state) - count;
  }
  if (status == LUA_ERRMEM || LuaState::of(state).budget_exceeded()) return lua_error(state);
  lua_pushvalue(state, 2);
  lua_insert(state, -2);
  lua_call(state, 1, 1);
  lua_pushboolean(state, 0);
  lua_insert(state, -2);
  return 2;
}

// The iterator of sorted_pairs: upvalue 1 holds the sorted keys, upvalue 2 the position.
int sorted_next(lua_State* state) {
  lua_Integer position = lua_tointeger(state, lua_upvalueindex(2));
  for (;;) {
    ++position;
    lua_pushinteger(state, position);
    lua_replace(state, lua_upvalueindex(2));
    if (lua_rawgeti(state, lua_upvalueindex(1), position) == LUA_TNIL) return 1;  // done: nil
    lua_pushvalue(state, -1);
    if (lua_gettable(state, 1) != LUA_TNIL) return 2;  // key, value
    lua_pop(state, 2);  // removed while iterating: skip it
  }
}

// One key of a table, with what sorting needs.
struct SortKey {
  int rank;            // 0 numbers, 1 strings, 2 anything else (kept in traversal order)
  double number;
  std::string_view text;
  int slot;            // index in the key table
};

// pairs(t) in a fixed order: numbers ascending, then strings (bytewise), then other keys.
// Honours __pairs like the standard pairs.
int sorted_pairs(lua_State* state) {
  luaL_checkany(state, 1);
  if (luaL_getmetafield(state, 1, "__pairs") != LUA_TNIL) {
    lua_pushvalue(state, 1);
    lua_call(state, 1, 3);
    return 3;
  }
  luaL_checktype(state, 1, LUA_TTABLE);
  lua_newtable(state);  // keys, in traversal order (keeps their strings alive)
  const int keys = lua_gettop(state);
  std::vector<SortKey> order;
  lua_pushnil(state);
  while (lua_next(state, 1)) {
    lua_pop(state, 1);
    const int slot = static_cast<int>(order.size()) + 1;
    lua_pushvalue(state, -1);
    lua_rawseti(state, keys, slot);
    SortKey key{2, 0.0, {}, slot};
    if (lua_type(state, -1) == LUA_TNUMBER) {
      key.rank = 0;
      key.number = lua_tonumber(state, -1);
    } else if (lua_type(state, -1) == LUA_TSTRING) {
      size_t size = 0;
      const char* text = lua_tolstring(state, -1, &size);  // a string key: no conversion happens
      key.rank = 1;
      key.text = std::string_view(text, size);
    }
    order.push_back(key);
  }
  const double n = static_cast<double>(order.size());
  LuaState::of(state).charge(state, n * std::log2(n + 2), "pairs: sorting the keys");
  std::stable_sort(order.begin(), order.end(), [](const SortKey& a, const SortKey& b) {
    if (a.rank != b.rank) return a.rank < b.rank;
    if (a.rank == 0) return a.number < b.number;
    if (a.rank == 1) return a.text < b.text;
    return false;
  });
  lua_createtable(state, static_cast<int>(order.size()), 0);
  for (std::size_t i = 0; i < order.size(); ++i) {
    lua_rawgeti(state, keys, order[i].slot);
    lua_rawseti(state, -2, static_cast<lua_Integer>(i) + 1);
  }
  lua_pushinteger(state, 0);
  lua_pushcclosure(state, sorted_next, 2);
  lua_pushvalue(state, 1);
  lua_pushnil(state);
  return 3;
}

}  // namespace

void open_sandbox(lua_State* state) {
  luaL_requiref(state, LUA_GNAME, luaopen_base, 1);
  luaL_requiref(state, LUA_STRLIBNAME, luaopen_string, 1);
  luaL_requiref(state, LUA_TABLIBNAME, luaopen_table, 1);
  luaL_requiref(state, LUA_MATHLIBNAME, luaopen_math, 1);
  luaL_requiref(state, LUA_UTF8LIBNAME, luaopen_utf8, 1);
  lua_pop(state, 5);

  for (const char* name : {"os", "io", "debug", "package", "coroutine"}) stub_library(state, name);
  for (const char* name : {"require", "dofile", "loadfile", "collectgarbage"}) stub_function(state, name);
  lua_pushnil(state);
  lua_setglobal(state, "warn");

  lua_pushcfunction(state, load_text);
  lua_setglobal(state, "load");
  lua_pushcfunction(state, print_to_stderr);
  lua_setglobal(state, "print");
  lua_pushcfunction(state, sorted_pairs);
  lua_setglobal(state, "pairs");
  lua_getglobal(state, "setmetatable");
  lua_pushcclosure(state, setmetatable_without_gc, 1);
  lua_setglobal(state, "setmetatable");
  lua_pushcfunction(state, xpcall_after_unwinding);
  lua_setglobal(state, "xpcall");
  bound_library_costs(state);

  lua_getglobal(state, LUA_STRLIBNAME);
  lua_pushnil(state);
  lua_setfield(state, -2, "dump");  // bytecode could not be loaded anyway; do not offer it
  lua_pop(state, 1);

  lua_getglobal(state, LUA_MATHLIBNAME);
  lua_getfield(state, -1, "randomseed");
  lua_pushvalue(state, -1);
  lua_pushinteger(state, 0);
  lua_call(state, 1, 0);  // a fixed seed: the same config gives the same numbers
  lua_pushcclosure(state, randomseed_explicit, 1);
  lua_setfield(state, -2, "randomseed");
  lua_pop(state, 1);
}

}  // namespace horde
