#include "dsl/lua/lua_function.h"

#include <lua.hpp>

namespace horde {

LuaFunction::~LuaFunction() {
  if (state && ref != LUA_NOREF && ref != LUA_REFNIL) luaL_unref(state->get(), LUA_REGISTRYINDEX, ref);
}

void LuaFunction::push(lua_State* target) const { lua_rawgeti(target, LUA_REGISTRYINDEX, ref); }

}  // namespace horde
