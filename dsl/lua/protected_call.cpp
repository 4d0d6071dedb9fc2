#include "dsl/lua/protected_call.h"

#include <lua.hpp>

#include <cctype>

namespace horde {
namespace {

// Applies the memory cap for the scope of one call into Lua.
class CappedScope {
 public:
  explicit CappedScope(LuaState& lua) : lua_(lua) { lua_.enter_capped(); }
  ~CappedScope() { lua_.leave_capped(); }
  CappedScope(const CappedScope&) = delete;
  CappedScope& operator=(const CappedScope&) = delete;

 private:
  LuaState& lua_;
};

// The message handler: turns any error object into text and appends the traceback.
int add_traceback(lua_State* state) {
  const char* message = lua_tostring(state, 1);
  if (!message) message = luaL_tolstring(state, 1, nullptr);
  luaL_traceback(state, state, message, 1);
  return 1;
}

// Splits "file:line: message" into a location and the message (the location is resolved to
// the full path when Lua shortened it).
void split_position(const LuaState& lua, const std::string& text, LuaFailure& failure) {
  failure.message = text;
  for (std::size_t colon = text.find(':'); colon != std::string::npos; colon = text.find(':', colon + 1)) {
    std::size_t end = colon + 1;
    while (end < text.size() && std::isdigit(static_cast<unsigned char>(text[end]))) ++end;
    if (end == colon + 1 || end + 1 >= text.size() || text[end] != ':' || text[end + 1] != ' ') continue;
    const std::string file = text.substr(0, colon);
    if (file.empty() || file.find('\n') != std::string::npos) return;
    failure.location = SourceLocation::in_lua(lua.resolve_source(file), std::stoi(text.substr(colon + 1, end - colon - 1)));
    failure.message = text.substr(end + 2);
    return;
  }
}

// Parses the handler's output: "file:line: message\nstack traceback:\n\t...".
LuaFailure parse_failure(const LuaState& lua, LuaFailure::Kind kind, const std::string& text) {
  LuaFailure failure;
  failure.kind = kind;
  const std::size_t split = text.find("\nstack traceback:");
  split_position(lua, split == std::string::npos ? text : text.substr(0, split), failure);
  if (split != std::string::npos) failure.traceback = text.substr(split + 1);
  return failure;
}

std::string mebibytes(std::size_t bytes) {
  const double mib = static_cast<double>(bytes) / (1024.0 * 1024.0);
  std::string text = std::to_string(mib);
  text.erase(text.find_last_not_of('0') + 1);
  if (text.back() == '.') text.pop_back();
  return text;
}

// The traceback as indented note lines, without the uninformative "[C]: in ?" frames.
std::string traceback_note(const std::string& traceback) {
  std::string out = "Lua traceback:";
  std::size_t start = traceback.find('\n');
  while (start != std::string::npos) {
    const std::size_t end = traceback.find('\n', start + 1);
    std::string line = traceback.substr(start + 1, end == std::string::npos ? std::string::npos : end - start - 1);
    const std::size_t first = line.find_first_not_of(" \t");
    line = first == std::string::npos ? "" : line.substr(first);
    if (!line.empty() && line != "[C]: in ?") out += "\n      " + line;
    start = end;
  }
  return out;
}

}  // namespace

std::optional<LuaFailure> load_chunk(LuaState& lua, std::string_view code, const std::string& chunk_name) {
  lua_State* state = lua.get();
  if (chunk_name.starts_with("@")) lua.add_source(chunk_name.substr(1));
  lua.start_budget();
  const int status = [&] {
    CappedScope capped(lua);
    return luaL_loadbufferx(state, code.data(), code.size(), chunk_name.c_str(), "t");
  }();
  if (status == LUA_OK) return std::nullopt;
  std::string text = lua_tostring(state, -1) ? lua_tostring(state, -1) : "unknown error";
  lua_pop(state, 1);
  if (status == LUA_ERRMEM) {
    LuaFailure failure;
    failure.kind = LuaFailure::Kind::memory;
    failure.message = "memory cap of " + mebibytes(lua.limits().memory_cap) + " MiB exceeded";
    return failure;
  }
  return parse_failure(lua, LuaFailure::Kind::syntax, text);
}

std::optional<LuaFailure> protected_call(LuaState& lua, int arguments, int results) {
  lua_State* state = lua.get();
  const int function = lua_gettop(state) - arguments;
  lua_pushcfunction(state, add_traceback);
  lua_insert(state, function);
  lua.start_budget();
  const int status = [&] {
    CappedScope capped(lua);
    return lua_pcall(state, arguments, results, function);
  }();
  lua_remove(state, function);
  if (status == LUA_OK) return std::nullopt;

  std::string text = lua_tostring(state, -1) ? lua_tostring(state, -1) : "unknown error";
  lua_pop(state, 1);
  if (status == LUA_ERRMEM || (lua.memory_refused() && text.find("not enough memory") != std::string::npos)) {
    // Lua does not run the message handler for memory errors: no traceback, but the
    // allocator remembered which line was running.
    LuaFailure failure;
    failure.kind = LuaFailure::Kind::memory;
    failure.message = "memory cap of " + mebibytes(lua.limits().memory_cap) + " MiB exceeded";
    if (!lua.memory_refused_at().empty()) {
      LuaFailure where;
      split_position(lua, lua.memory_refused_at() + ": x", where);
      failure.location = where.location;
    }
    return failure;
  }
  return parse_failure(lua, lua.budget_exceeded() ? LuaFailure::Kind::budget : LuaFailure::Kind::runtime, text);
}

std::optional<LuaFailure> protected_c_call(LuaState& lua, int (*function)(lua_State*), int arguments, int results) {
  lua_State* state = lua.get();
  lua_pushcfunction(state, function);
  lua_insert(state, lua_gettop(state) - arguments);
  return protected_call(lua, arguments, results);
}

Diagnostic& report_lua_failure(const LuaFailure& failure, const SourceLocation& fallback, const KeyPath& path,
                               Diagnostics& diagnostics) {
  std::string message;
  switch (failure.kind) {
    case LuaFailure::Kind::syntax: message = "Lua syntax error: " + failure.message; break;
    case LuaFailure::Kind::runtime: message = "Lua error: " + failure.message; break;
    case LuaFailure::Kind::budget:
    case LuaFailure::Kind::memory: message = failure.message; break;
  }
  const bool located = failure.location.origin != Origin::unknown;
  Diagnostic& diagnostic = diagnostics.error(located ? failure.location : fallback, path, message);
  if (!failure.traceback.empty()) diagnostic.note(traceback_note(failure.traceback));
  return diagnostic;
}

}  // namespace horde
