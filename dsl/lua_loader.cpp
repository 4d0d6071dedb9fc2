#include "dsl/lua_loader.h"

#include <lua.hpp>

#include <algorithm>
#include <set>

#include "dsl/lua/location_tags.h"
#include "dsl/lua/lua_function.h"
#include "dsl/lua/stack_guard.h"
#include "dsl/read_file.h"

namespace horde {
namespace {

constexpr int kMaxDepth = 200;

// One key of a Lua table: an integer (list position) or a string.
struct TableKey {
  bool is_integer = false;
  lua_Integer integer = 0;
  std::string text;
};

// Converts Lua values (on the stack) into spec nodes.
class TableConverter {
 public:
  TableConverter(LuaContext& lua, Diagnostics& diagnostics, std::size_t max_values)
      : lua_(lua), state_(lua.state()->get()), diagnostics_(diagnostics), values_left_(max_values),
        max_values_(max_values) {}

  Spec convert(int index, const SourceLocation& inherited, const KeyPath& path, int depth) {
    index = lua_absindex(state_, index);
    if (exhausted_) return Spec::null(inherited);
    if (values_left_ == 0) {
      // A table is converted at every reference: {t, t, ...} 10^4 times of t of 10^4 is 10^8 values.
      exhausted_ = true;
      diagnostics_.error(tagged_location(state_, index).value_or(inherited), path,
                         "the config expands to more than " + std::to_string(max_values_) +
                             " values (a table referenced many times counts at every reference); a config file "
                             "may hold at most that many");
      return Spec::null(inherited);
    }
    --values_left_;
    switch (lua_type(state_, index)) {
      case LUA_TNIL: return Spec::null(inherited);
      case LUA_TBOOLEAN: return Spec::boolean(lua_toboolean(state_, index) != 0, inherited);
      case LUA_TNUMBER:
        return lua_isinteger(state_, index) ? Spec::integer(lua_tointeger(state_, index), inherited)
                                            : Spec::real(lua_tonumber(state_, index), inherited);
      case LUA_TSTRING: {
        size_t size = 0;
        const char* text = lua_tolstring(state_, index, &size);
        return Spec::string(std::string(text, size), inherited);
      }
      case LUA_TFUNCTION: {
        Spec::FunctionPtr function = lua_.make_closure(index, inherited);
        return Spec::function(function, function->defined_at);
      }
      case LUA_TTABLE: return convert_table(index, inherited, path, depth);
      default:
        diagnostics_.error(inherited, path,
                           std::string("a Lua ") + luaL_typename(state_, index) + " cannot be a config value");
        return Spec::null(inherited);
    }
  }

 private:
  Spec convert_table(int index, const SourceLocation& inherited, const KeyPath& path, int depth) {
    const SourceLocation where = tagged_location(state_, index).value_or(inherited);
    const void* identity = lua_topointer(state_, index);
    if (depth > kMaxDepth || open_tables_.count(identity)) {
      diagnostics_.error(where, path, depth > kMaxDepth ? "tables nested too deeply" : "a table that contains itself");
      return Spec::null(where);
    }
    luaL_checkstack(state_, 8, "config tables nested too deeply");
    std::vector<TableKey> keys;
    if (!collect_keys(index, where, path, keys)) return Spec::null(where);
    open_tables_.insert(identity);
    Spec result = keys.empty() || !keys.front().is_integer ? convert_map(index, keys, where, path, depth)
                                                           : convert_list(index, keys, where, path, depth);
    open_tables_.erase(identity);
    return result;
  }

  // Reads the keys of the table at `index`, sorted; false (error reported) if they are not
  // all 1..n or all strings.
  bool collect_keys(int index, const SourceLocation& where, const KeyPath& path, std::vector<TableKey>& keys) {
    bool integers = false, strings = false;
    lua_pushnil(state_);
    while (lua_next(state_, index)) {
      lua_pop(state_, 1);
      TableKey key;
      if (lua_type(state_, -1) == LUA_TNUMBER && lua_isinteger(state_, -1)) {
        key.is_integer = true;
        key.integer = lua_tointeger(state_, -1);
        integers = true;
      } else if (lua_type(state_, -1) == LUA_TSTRING) {
        key.text = lua_tostring(state_, -1);
        strings = true;
      } else {
        diagnostics_.error(where, path,
                           std::string("table keys must be strings or list positions, not a ") +
                               luaL_typename(state_, -1));
        lua_pop(state_, 1);
        return false;
      }
      keys.push_back(std::move(key));
    }
    if (integers && strings) {
      diagnostics_.error(where, path, "a table mixes list entries and named keys");
      return false;
    }
    std::sort(keys.begin(), keys.end(), [](const TableKey& a, const TableKey& b) {
      return a.is_integer ? a.integer < b.integer : a.text < b.text;
    });
    for (std::size_t i = 0; integers && i < keys.size(); ++i) {
      if (keys[i].integer != static_cast<lua_Integer>(i) + 1) {
        diagnostics_.error(where, path, "a list table must have the keys 1..n without holes");
        return false;
      }
    }
    return true;
  }

  Spec convert_list(int index, const std::vector<TableKey>& keys, const SourceLocation& where, const KeyPath& path,
                    int depth) {
    Spec::List items;
    items.reserve(keys.size());
    for (std::size_t i = 0; i < keys.size(); ++i) {
      lua_rawgeti(state_, index, keys[i].integer);
      items.push_back(convert(-1, where, path.index(i), depth + 1));
      lua_pop(state_, 1);
    }
    return Spec::list(std::move(items), where);
  }

  Spec convert_map(int index, const std::vector<TableKey>& keys, const SourceLocation& where, const KeyPath& path,
                   int depth) {
    Spec::Map entries;
    entries.reserve(keys.size());
    for (const TableKey& key : keys) {
      lua_pushlstring(state_, key.text.data(), key.text.size());
      lua_rawget(state_, index);
      entries.push_back(Spec::Entry{key.text, where, convert(-1, where, path.key(key.text), depth + 1)});
      lua_pop(state_, 1);
    }
    return Spec::map(std::move(entries), where);
  }

  LuaContext& lua_;
  lua_State* state_;
  Diagnostics& diagnostics_;
  std::set<const void*> open_tables_;  // tables being converted (cycle check)
  std::size_t values_left_;            // values this file may still convert to
  std::size_t max_values_;             // the budget it started with
  bool exhausted_ = false;             // the budget ran out: convert nothing more
};

}  // namespace

std::optional<Spec> load_lua_text(std::string_view code, const std::string& file, LuaContext& lua,
                                  Diagnostics& diagnostics, const ConfigLimits& limits) {
  lua_State* L = lua.state()->get();
  StackGuard guard(L);
  if (!lua.run_file_chunk(code, file, diagnostics)) return std::nullopt;
  if (!lua_istable(L, -1)) {
    diagnostics.error(SourceLocation::in_lua(file, 0),
                      std::string("a Lua config must return a table, got ") + luaL_typename(L, -1));
    return std::nullopt;
  }
  const std::size_t errors_before = diagnostics.error_count();
  TableConverter converter(lua, diagnostics, limits.values);
  Spec spec = converter.convert(-1, SourceLocation::in_lua(file, 0), KeyPath(), 0);
  if (diagnostics.error_count() > errors_before) return std::nullopt;
  return spec;
}

std::optional<Spec> load_lua_file(const std::string& path, LuaContext& lua, Diagnostics& diagnostics,
                                  const ConfigLimits& limits) {
  std::string error;
  std::optional<std::string> code = read_file(path, &error, limits.file_bytes);
  if (!code) {
    diagnostics.error(SourceLocation::in_lua(path, 0), error);
    return std::nullopt;
  }
  lua.add_file(path);
  return load_lua_text(*code, path, lua, diagnostics, limits);
}

}  // namespace horde
