#include "dsl/lua/lua_signal_function.h"

#include <lua.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "dsl/did_you_mean.h"
#include "dsl/lua/lua_state.h"
#include "dsl/lua/protected_call.h"

namespace horde {
namespace {

// The error for s.name when no signal has that name, with the closest known name when one is
// near (the names are the keys of upvalue 1; gathered only on this error path). The message is
// built in an inner scope: lua_error unwinds with longjmp, past C++ destructors.
int unknown_signal(lua_State* L, const char* name) {
  {
    std::vector<std::string> names;
    lua_pushnil(L);
    while (lua_next(L, lua_upvalueindex(1)) != 0) {
      if (lua_type(L, -2) == LUA_TSTRING) names.emplace_back(lua_tostring(L, -2));
      lua_pop(L, 1);
    }
    std::sort(names.begin(), names.end());  // the same suggestion whatever the table's order
    const auto near = closest_match(name, names);
    const std::string message =
        "unknown signal '" + std::string(name) + "'" + (near ? " (did you mean '" + *near + "'?)" : std::string());
    luaL_where(L, 1);
    lua_pushstring(L, message.c_str());
    lua_concat(L, 2);
  }
  return lua_error(L);
}

// __index of the view: upvalue 1 maps names to 0-based slots; the userdata holds the values.
int view_index(lua_State* L) {
  const double* const* current = static_cast<const double* const*>(lua_touserdata(L, 1));
  if (lua_type(L, 2) != LUA_TSTRING) return luaL_error(L, "signals are read by name (s.name), not by %s", luaL_typename(L, 2));
  lua_pushvalue(L, 2);
  if (lua_rawget(L, lua_upvalueindex(1)) != LUA_TNUMBER) return unknown_signal(L, lua_tostring(L, 2));
  const lua_Integer slot = lua_tointeger(L, -1);
  lua_pushnumber(L, (*current)[slot]);
  return 1;
}

// #t with metamethods (run under protected_c_call): argument t; result its length.
int length_of(lua_State* L) {
  lua_pushinteger(L, luaL_len(L, 1));
  return 1;
}

int view_newindex(lua_State* L) { return luaL_error(L, "signals are read-only (s.%s = ...)", lua_tostring(L, 2)); }

std::string where(const LuaFunction& f, const std::string& role) {
  std::string at = f.defined_at.str();
  return "Lua function" + (at.empty() ? std::string() : " at " + at) + (role.empty() ? "" : " (" + role + ")");
}

[[noreturn]] void fail(const LuaFunction& f, const std::string& role, const LuaFailure& failure) {
  std::string message = where(f, role) + ": " + failure.message;
  if (failure.location.line > 0 && failure.location.str() != f.defined_at.str())
    message = where(f, role) + ": " + failure.location.str() + ": " + failure.message;
  if (!failure.traceback.empty()) message += "\n" + failure.traceback;
  throw std::runtime_error(message);
}

}  // namespace

LuaSignalView::LuaSignalView(std::shared_ptr<LuaState> state, const std::vector<std::string>& names)
    : state_(std::move(state)) {
  lua_State* L = state_->get();
  current_ = static_cast<const double**>(lua_newuserdatauv(L, sizeof(const double*), 0));
  *current_ = nullptr;
  lua_createtable(L, 0, 3);  // metatable
  lua_createtable(L, 0, static_cast<int>(names.size()));
  for (std::size_t k = 0; k < names.size(); ++k) {
    lua_pushinteger(L, static_cast<lua_Integer>(k));
    lua_setfield(L, -2, names[k].c_str());
  }
  lua_pushcclosure(L, view_index, 1);
  lua_setfield(L, -2, "__index");
  lua_pushcfunction(L, view_newindex);
  lua_setfield(L, -2, "__newindex");
  lua_pushstring(L, "horde signals");
  lua_setfield(L, -2, "__metatable");
  lua_setmetatable(L, -2);
  ref_ = luaL_ref(L, LUA_REGISTRYINDEX);
}

LuaSignalView::~LuaSignalView() {
  if (ref_ >= 0) luaL_unref(state_->get(), LUA_REGISTRYINDEX, ref_);
}

void LuaSignalView::set(std::span<const double> values) const noexcept { *current_ = values.data(); }

void LuaSignalView::push() const { lua_rawgeti(state_->get(), LUA_REGISTRYINDEX, ref_); }

LuaSignalFunction::LuaSignalFunction(std::shared_ptr<const LuaFunction> function,
                                     std::shared_ptr<const LuaSignalView> view, std::string role)
    : function_(std::move(function)), view_(std::move(view)), role_(std::move(role)) {}

double LuaSignalFunction::evaluate(std::span<const double> signals) const {
  LuaState& lua = view_->state();
  lua_State* L = lua.get();
  view_->set(signals);
  function_->push(L);
  view_->push();
  if (auto failure = protected_call(lua, 1, 1)) fail(*function_, role_, *failure);
  int is_number = 0;
  const double value = lua_tonumberx(L, -1, &is_number);
  if (!is_number) {
    const std::string got = luaL_typename(L, -1);
    lua_pop(L, 1);
    throw std::runtime_error(where(*function_, role_) + ": returned " + got + ", expected a number");
  }
  lua_pop(L, 1);
  // A NaN or infinity would surface later as a demon's TD error; name the function instead.
  if (!std::isfinite(value)) throw std::runtime_error(where(*function_, role_) + ": returned " + std::to_string(value) +
                                                      ", expected a finite number");
  return value;
}

std::string LuaSignalFunction::describe() const { return where(*function_, role_); }

LuaPolicyFunction::LuaPolicyFunction(std::shared_ptr<const LuaFunction> function,
                                     std::shared_ptr<const LuaSignalView> view, std::string role)
    : function_(std::move(function)), view_(std::move(view)), role_(std::move(role)) {}

void LuaPolicyFunction::probabilities(std::span<const double> signals, std::span<Real> probs) const {
  LuaState& lua = view_->state();
  lua_State* L = lua.get();
  view_->set(signals);
  function_->push(L);
  view_->push();
  if (auto failure = protected_call(lua, 1, 1)) fail(*function_, role_, *failure);
  if (!lua_istable(L, -1)) {
    const std::string got = luaL_typename(L, -1);
    lua_pop(L, 1);
    throw std::runtime_error(where(*function_, role_) + ": returned " + got + ", expected a list of " +
                             std::to_string(probs.size()) + " probabilities");
  }
  lua_pushvalue(L, -1);
  if (auto failure = protected_c_call(lua, length_of, 1, 1)) {  // the list's __len may fail
    lua_pop(L, 1);
    fail(*function_, role_, *failure);
  }
  const lua_Integer n = lua_tointeger(L, -1);
  lua_pop(L, 1);
  if (n != static_cast<lua_Integer>(probs.size())) {
    lua_pop(L, 1);
    throw std::runtime_error(where(*function_, role_) + ": returned " + std::to_string(n) + " probabilities, expected " +
                             std::to_string(probs.size()) + " (one per action)");
  }
  for (lua_Integer a = 1; a <= n; ++a) {
    lua_rawgeti(L, -1, a);
    int is_number = 0;
    const double p = lua_tonumberx(L, -1, &is_number);
    lua_pop(L, 1);
    if (!is_number || !std::isfinite(p)) {
      lua_pop(L, 1);
      throw std::runtime_error(where(*function_, role_) + ": probability " + std::to_string(a) + " is " +
                               (is_number ? std::to_string(p) : std::string("not a number")) +
                               ", expected a finite number");
    }
    probs[static_cast<std::size_t>(a - 1)] = static_cast<Real>(p);
  }
  lua_pop(L, 1);
}

std::string LuaPolicyFunction::describe() const { return where(*function_, role_); }

}  // namespace horde
