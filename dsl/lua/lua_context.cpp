#include "dsl/lua/lua_context.h"

#include <lua.hpp>

#include <algorithm>
#include <cstdio>

#include "dsl/lua/location_tags.h"
#include "dsl/lua/lua_function.h"
#include "dsl/lua/protected_call.h"
#include "dsl/lua/sandbox.h"
#include "dsl/lua/stack_guard.h"
#include "dsl/config_limits.h"
#include "dsl/did_you_mean.h"
#include "dsl/read_file.h"

namespace horde {
namespace {

std::string chunk_name_for(const SourceLocation& where) {
  return std::string(where.in_a_file() ? "@" : "=").append(where.in_a_file() ? where.file : where.str());
}

// Names of the function values in the table at `index` (sorted), for "did you mean".
std::vector<std::string> function_names(lua_State* state, int index) {
  std::vector<std::string> names;
  if (!lua_istable(state, index)) return names;
  index = lua_absindex(state, index);
  lua_pushnil(state);
  while (lua_next(state, index)) {
    if (lua_type(state, -2) == LUA_TSTRING && lua_isfunction(state, -1)) names.push_back(lua_tostring(state, -2));
    lua_pop(state, 1);
  }
  std::sort(names.begin(), names.end());
  return names;
}

// t[name] with metamethods (run under protected_c_call): arguments t, name; result the value.
int get_field(lua_State* state) {
  lua_gettable(state, 1);
  return 1;
}

}  // namespace

LuaContext::LuaContext(LuaLimits limits) : limits_(limits) {}

const std::shared_ptr<LuaState>& LuaContext::state() {
  if (!state_) {
    state_ = std::make_shared<LuaState>(limits_);
    open_sandbox(state_->get());
    install_location_helpers(state_->get());
  }
  return state_;
}

void LuaContext::add_file(const std::string& path) {
  if (std::find(files_.begin(), files_.end(), path) == files_.end()) files_.push_back(path);
}

void LuaContext::push_fresh_environment() {
  lua_State* L = state()->get();
  lua_newtable(L);
  lua_createtable(L, 0, 1);
  lua_pushglobaltable(L);
  lua_setfield(L, -2, "__index");
  lua_setmetatable(L, -2);
}

bool LuaContext::run_file_chunk(std::string_view code, const std::string& file, Diagnostics& diagnostics) {
  LuaState& lua = *state();
  lua_State* L = lua.get();
  const SourceLocation where = SourceLocation::in_lua(file, 0);
  if (auto failure = load_chunk(lua, code, "@" + file)) {
    report_lua_failure(*failure, where, KeyPath(), diagnostics);
    return false;
  }
  push_fresh_environment();
  lua_setupvalue(L, -2, 1);  // the chunk's _ENV
  if (auto failure = protected_call(lua, 0, 1)) {
    report_lua_failure(*failure, where, KeyPath(), diagnostics);
    return false;
  }
  return true;
}

Spec::FunctionPtr LuaContext::make_closure(int index, const SourceLocation& fallback) {
  return bind_function(index, fallback);
}

std::shared_ptr<LuaFunction> LuaContext::bind_function(int index, const SourceLocation& fallback) {
  lua_State* L = state()->get();
  index = lua_absindex(L, index);
  auto function = std::make_shared<LuaFunction>();
  function->form = LuaFunction::Form::closure;
  function->state = state_;
  function->defined_at = fallback;
  lua_Debug debug;
  lua_pushvalue(L, index);
  if (lua_getinfo(L, ">S", &debug) && debug.what[0] != 'C' && debug.linedefined >= 0) {
    function->defined_at = SourceLocation::in_lua(state_->resolve_source(debug.short_src), debug.linedefined);
  }
  char pointer[32];
  std::snprintf(pointer, sizeof pointer, "%p", lua_topointer(L, index));
  function->identity = std::string("closure:") + pointer;
  lua_pushvalue(L, index);
  function->ref = luaL_ref(L, LUA_REGISTRYINDEX);
  return function;
}

Spec::FunctionPtr LuaContext::compile_inline(const std::string& source, const SourceLocation& where,
                                             const KeyPath& path, Diagnostics& diagnostics) {
  LuaState& lua = *state();
  lua_State* L = lua.get();
  StackGuard guard(L);
  // Leading newlines make Lua's line numbers those of the YAML file.
  const int padding = where.in_a_file() && where.line > 1 ? where.line - 1 : 0;
  const std::string code = std::string(static_cast<std::size_t>(padding), '\n') + "return " + source;
  std::optional<LuaFailure> failure = load_chunk(lua, code, chunk_name_for(where));
  if (!failure) {
    push_fresh_environment();
    lua_setupvalue(L, -2, 1);
    failure = protected_call(lua, 0, 1);
  }
  if (failure) {
    std::string message = failure->kind == LuaFailure::Kind::syntax    ? "Lua syntax error: "
                          : failure->kind == LuaFailure::Kind::runtime ? "Lua error: "
                                                                       : "";
    message += failure->message;
    if (failure->location.line > 0 && failure->location.line != where.line) {
      message += " (line " + std::to_string(failure->location.line) + ")";
    }
    diagnostics.error(where, path, message);
    return nullptr;
  }
  if (!lua_isfunction(L, -1)) {
    diagnostics.error(where, path,
                      std::string("expected a Lua function expression such as 'function(s) return s.x end', got ") +
                          luaL_typename(L, -1));
    return nullptr;
  }
  std::shared_ptr<LuaFunction> function = bind_function(-1, where);
  function->form = LuaFunction::Form::inline_source;
  function->source = source;
  function->defined_at = where;
  function->identity = "lua:" + source;
  return function;
}

int LuaContext::load_module(const std::string& path, const SourceLocation& where, const KeyPath& path_in_config,
                            Diagnostics& diagnostics) {
  if (auto known = modules_.find(path); known != modules_.end()) return known->second;
  lua_State* L = state()->get();
  int& ref = modules_[path];
  ref = LUA_REFNIL;
  std::string error;
  std::optional<std::string> code = read_file(path, &error, ConfigLimits().file_bytes);
  if (!code) {
    diagnostics.error(where, path_in_config, error);
    return ref;
  }
  add_file(path);
  LuaState& lua = *state_;
  if (auto failure = load_chunk(lua, *code, "@" + path)) {
    report_lua_failure(*failure, SourceLocation::in_lua(path, 0), path_in_config, diagnostics);
    return ref;
  }
  push_fresh_environment();
  lua_pushvalue(L, -1);
  lua_insert(L, -3);           // env, chunk, env
  lua_setupvalue(L, -2, 1);    // env, chunk
  if (auto failure = protected_call(lua, 0, 1)) {
    lua_pop(L, 1);
    report_lua_failure(*failure, SourceLocation::in_lua(path, 0), path_in_config, diagnostics);
    return ref;
  }
  lua_createtable(L, 2, 0);    // env, result, {result, env}
  lua_insert(L, -3);
  lua_rawseti(L, -3, 1);
  lua_rawseti(L, -2, 2);
  ref = luaL_ref(L, LUA_REGISTRYINDEX);
  return ref;
}

Spec::FunctionPtr LuaContext::file_function(const std::string& path, const std::string& shown_path,
                                            const std::string& name, const SourceLocation& where,
                                            const KeyPath& path_in_config, Diagnostics& diagnostics) {
  const int module = load_module(path, where, path_in_config, diagnostics);
  if (module == LUA_REFNIL) return nullptr;
  lua_State* L = state_->get();
  StackGuard guard(L);
  lua_rawgeti(L, LUA_REGISTRYINDEX, module);
  lua_rawgeti(L, -1, 1);  // the file's result
  lua_rawgeti(L, -2, 2);  // its environment (the globals it defined)
  const int result = lua_absindex(L, -2), environment = lua_absindex(L, -1);
  bool found = false;
  if (lua_istable(L, result)) {
    lua_pushvalue(L, result);
    lua_pushstring(L, name.c_str());
    if (auto failure = protected_c_call(*state_, get_field, 2, 1)) {  // the table's __index may fail
      report_lua_failure(*failure, where, path_in_config, diagnostics);
      return nullptr;
    }
    found = lua_isfunction(L, -1);
    if (!found) lua_pop(L, 1);
  }
  if (!found) {
    lua_pushstring(L, name.c_str());
    lua_rawget(L, environment);
    found = lua_isfunction(L, -1);
  }
  if (!found) {
    std::vector<std::string> names = function_names(L, result);
    for (const std::string& global : function_names(L, environment)) names.push_back(global);
    Diagnostic& diagnostic =
        diagnostics.error(where, path_in_config, "no function '" + name + "' in " + path);
    diagnostic.suggest(name, names);
    if (!names.empty() && !closest_match(name, names)) {
      std::string list;
      for (const std::string& known : names) list += (list.empty() ? "" : ", ") + known;
      diagnostic.note("it defines: " + list);
    }
    return nullptr;
  }
  std::shared_ptr<LuaFunction> function = bind_function(-1, where);
  function->form = LuaFunction::Form::file_function;
  function->file = shown_path;
  function->name = name;
  function->identity = "file:" + path + "#" + name;
  return function;
}

}  // namespace horde
