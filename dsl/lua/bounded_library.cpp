#include "dsl/lua/bounded_library.h"

#include <lua.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "dsl/lua/lua_state.h"

namespace horde {
namespace {

constexpr double kBytesPerInstruction = 16;  // copying 16 bytes in C costs about one VM instruction

// The index just past the set `[...]` that starts at `at` (Lua's classEnd).
std::size_t skip_set(std::string_view pattern, std::size_t at) {
  std::size_t i = at + 1;
  if (i < pattern.size() && pattern[i] == '^') ++i;
  do {
    if (i >= pattern.size()) return pattern.size();
    if (pattern[i++] == '%' && i < pattern.size()) ++i;
  } while (i < pattern.size() && pattern[i] != ']');
  return std::min(i + 1, pattern.size());
}

// Calls the original library function (upvalue 1) with every argument; returns its results.
int call_original(lua_State* state) {
  lua_pushvalue(state, lua_upvalueindex(1));
  lua_insert(state, 1);
  lua_call(state, lua_gettop(state) - 1, LUA_MULTRET);
  return lua_gettop(state);
}

// string.find / match / gmatch / gsub (upvalue 2: the name): charges the pattern's steps.
int charged_pattern(lua_State* state) {
  std::size_t subject = 0, pattern = 0;
  luaL_checklstring(state, 1, &subject);
  const char* text = luaL_checklstring(state, 2, &pattern);
  const char* name = lua_tostring(state, lua_upvalueindex(2));
  const bool plain = std::string_view(name) == "string.find" && lua_toboolean(state, 4);
  const bool anchors = std::string_view(name) != "string.gmatch";  // gmatch reads '^' as a character
  const double steps =
      plain ? static_cast<double>(subject + pattern) : pattern_steps(subject, {text, pattern}, anchors);
  char what[160];
  std::snprintf(what, sizeof what, "%s: this pattern on %zu bytes may take %.3g steps", name, subject, steps);
  LuaState::of(state).charge(state, steps, what);
  return call_original(state);
}

// string.rep(s, n [, sep]): charges the bytes it would make before making them.
int charged_rep(lua_State* state) {
  std::size_t size = 0, separator = 0;
  luaL_checklstring(state, 1, &size);
  const lua_Integer count = luaL_checkinteger(state, 2);
  luaL_optlstring(state, 3, "", &separator);
  const double bytes = std::max<double>(0, static_cast<double>(count)) * static_cast<double>(size + separator);
  char what[120];
  std::snprintf(what, sizeof what, "string.rep: %.3g bytes", bytes);
  LuaState::of(state).charge(state, bytes / kBytesPerInstruction, what);
  return call_original(state);
}

// The element count of table.concat(t, sep, i, j) or table.move(a, f, e, t): e - f + 1.
double span_of(lua_State* state, int first_arg, int last_arg) {
  const lua_Integer first = luaL_optinteger(state, first_arg, 1);
  const lua_Integer last =
      lua_isnoneornil(state, last_arg) ? static_cast<lua_Integer>(luaL_len(state, 1)) : luaL_checkinteger(state, last_arg);
  return last < first ? 0 : static_cast<double>(last) - static_cast<double>(first) + 1;
}

// table.concat(t [, sep [, i [, j]]]): one instruction per element before, the bytes after.
int charged_concat(lua_State* state) {
  const double elements = span_of(state, 3, 4);
  char what[120];
  std::snprintf(what, sizeof what, "table.concat: %.3g elements", elements);
  LuaState::of(state).charge(state, elements, what);
  const int results = call_original(state);
  std::size_t bytes = 0;
  lua_tolstring(state, -1, &bytes);
  std::snprintf(what, sizeof what, "table.concat: %zu bytes", bytes);
  LuaState::of(state).charge(state, static_cast<double>(bytes) / kBytesPerInstruction, what);
  return results;
}

// table.move(a1, f, e, t [, a2]): one instruction per element moved.
int charged_move(lua_State* state) {
  const lua_Integer first = luaL_checkinteger(state, 2), last = luaL_checkinteger(state, 3);
  const double elements = last < first ? 0 : static_cast<double>(last) - static_cast<double>(first) + 1;
  char what[120];
  std::snprintf(what, sizeof what, "table.move: %.3g elements", elements);
  LuaState::of(state).charge(state, elements, what);
  return call_original(state);
}

// table.sort(t [, comp]): n log2 n comparisons (a Lua comparator is counted by the hook as well).
int charged_sort(lua_State* state) {
  const double n = static_cast<double>(luaL_len(state, 1));
  char what[120];
  std::snprintf(what, sizeof what, "table.sort: %.3g elements", n);
  LuaState::of(state).charge(state, n * std::log2(n + 2), what);
  return call_original(state);
}

// Replaces `library.name` by `charged` with the original as upvalue 1 and the full name as 2.
void replace(lua_State* state, const char* library, const char* name, lua_CFunction charged) {
  lua_getglobal(state, library);
  lua_getfield(state, -1, name);
  lua_pushfstring(state, "%s.%s", library, name);
  lua_pushcclosure(state, charged, 2);
  lua_setfield(state, -2, name);
  lua_pop(state, 1);
}

}  // namespace

double pattern_steps(std::size_t subject_bytes, std::string_view pattern, bool anchors) {
  int repetitions = 0, optionals = 0;
  const bool anchored = anchors && !pattern.empty() && pattern[0] == '^';
  bool trailing = false;  // the last item is a repetition with nothing after it: it never backtracks
  std::size_t i = anchored ? 1 : 0;
  while (i < pattern.size()) {
    const char c = pattern[i];
    if (c == '(' || c == ')' || (c == '$' && i + 1 == pattern.size())) {
      ++i;
      continue;
    }
    trailing = false;
    if (c == '%' && i + 1 < pattern.size()) {
      const char kind = pattern[i + 1];
      if (kind == 'b') {  // %bxy: a balanced match scans to the end
        ++repetitions;
        i += 4;
        continue;
      }
      if (kind == 'f') {  // %f[set]: a frontier, one step
        i = i + 2 < pattern.size() ? skip_set(pattern, i + 2) : pattern.size();
        continue;
      }
      if (kind >= '0' && kind <= '9') {  // a back reference compares a capture's length
        ++repetitions;
        i += 2;
        continue;
      }
      i += 2;
    } else if (c == '[') {
      i = skip_set(pattern, i);
    } else {
      ++i;
    }
    if (i < pattern.size() && (pattern[i] == '*' || pattern[i] == '+' || pattern[i] == '-')) {
      ++repetitions;
      ++i;
      trailing = pattern.find_first_not_of(")", i) == std::string_view::npos ||
                 pattern.substr(pattern.find_first_not_of(")", i)) == "$";
    } else if (i < pattern.size() && pattern[i] == '?') {
      ++optionals;
      ++i;
    }
  }
  const int exponent = std::max(1, std::min(repetitions, 64) + (anchored ? 0 : 1) - (trailing ? 1 : 0));
  const double n = static_cast<double>(subject_bytes) + 1;
  return std::pow(n, exponent) * std::pow(2.0, std::min(optionals, 64)) * (static_cast<double>(pattern.size()) + 1);
}

void bound_library_costs(lua_State* state) {
  for (const char* name : {"find", "match", "gmatch", "gsub"}) replace(state, LUA_STRLIBNAME, name, charged_pattern);
  replace(state, LUA_STRLIBNAME, "rep", charged_rep);
  replace(state, LUA_TABLIBNAME, "concat", charged_concat);
  replace(state, LUA_TABLIBNAME, "move", charged_move);
  replace(state, LUA_TABLIBNAME, "sort", charged_sort);
}

}  // namespace horde
