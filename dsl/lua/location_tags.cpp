#include "dsl/lua/location_tags.h"

#include <lua.hpp>

#include "dsl/lua/lua_state.h"
#include "dsl/lua/stack_guard.h"

namespace horde {
namespace {

constexpr const char* kTagsKey = "horde.location_tags";  // registry: weak table -> {src, line}

// horde.demon(t) / horde.table(t): records the caller's file:line for t and returns t.
int tag_table(lua_State* state) {
  luaL_checktype(state, 1, LUA_TTABLE);
  lua_settop(state, 1);
  lua_Debug debug;
  if (lua_getstack(state, 1, &debug) && lua_getinfo(state, "Sl", &debug) && debug.currentline > 0) {
    lua_getfield(state, LUA_REGISTRYINDEX, kTagsKey);
    lua_pushvalue(state, 1);
    lua_createtable(state, 2, 0);
    lua_pushstring(state, debug.short_src);
    lua_rawseti(state, -2, 1);
    lua_pushinteger(state, debug.currentline);
    lua_rawseti(state, -2, 2);
    lua_rawset(state, -3);
    lua_pop(state, 1);
  }
  return 1;
}

}  // namespace

void install_location_helpers(lua_State* state) {
  lua_newtable(state);  // weak-keyed: tagging does not keep tables alive
  lua_newtable(state);
  lua_pushstring(state, "k");
  lua_setfield(state, -2, "__mode");
  lua_setmetatable(state, -2);
  lua_setfield(state, LUA_REGISTRYINDEX, kTagsKey);

  lua_newtable(state);
  lua_pushcfunction(state, tag_table);
  lua_setfield(state, -2, "demon");
  lua_pushcfunction(state, tag_table);
  lua_setfield(state, -2, "table");
  lua_setglobal(state, "horde");
}

std::optional<SourceLocation> tagged_location(lua_State* state, int index) {
  StackGuard guard(state);
  index = lua_absindex(state, index);
  lua_getfield(state, LUA_REGISTRYINDEX, kTagsKey);
  lua_pushvalue(state, index);
  if (lua_rawget(state, -2) != LUA_TTABLE) return std::nullopt;
  lua_rawgeti(state, -1, 1);
  lua_rawgeti(state, -2, 2);
  const std::string src = lua_tostring(state, -2);
  return SourceLocation::in_lua(LuaState::of(state).resolve_source(src), static_cast<int>(lua_tointeger(state, -1)));
}

}  // namespace horde
