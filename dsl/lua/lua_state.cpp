#include "dsl/lua/lua_state.h"

#include <lua.hpp>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace horde {
namespace {

// Lua calls this on an error outside any protected call; we never do that, so reaching it is a bug.
int panic(lua_State* state) {
  const char* message = lua_tostring(state, -1);
  std::fprintf(stderr, "horde: unprotected Lua error: %s\n", message ? message : "(no message)");
  std::abort();
}

}  // namespace

LuaState::LuaState(LuaLimits limits) : limits_(limits) {
  state_ = lua_newstate(&LuaState::allocate, this);
  if (!state_) throw std::runtime_error("cannot create a Lua state (memory cap too small?)");
  *static_cast<LuaState**>(lua_getextraspace(state_)) = this;
  lua_atpanic(state_, panic);
  start_budget();
}

LuaState::~LuaState() {
  closing_ = true;
  lua_close(state_);
}

LuaState& LuaState::of(lua_State* state) { return **static_cast<LuaState**>(lua_getextraspace(state)); }

void LuaState::start_budget() {
  stop_ = LuaStop::none;
  memory_refused_ = false;
  memory_refused_at_.clear();
  const bool counting = limits_.instruction_budget > 0;
  const bool watched = limits_.wall_clock_seconds > 0 || limits_.interrupt;
  if (!counting && !watched) {
    lua_sethook(state_, nullptr, 0, 0);
    return;
  }
  remaining_ = counting ? limits_.instruction_budget : std::numeric_limits<std::int64_t>::max();
  if (limits_.wall_clock_seconds > 0) {
    deadline_ = std::chrono::steady_clock::now() +
                std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                    std::chrono::duration<double>(limits_.wall_clock_seconds));
  }
  period_ = static_cast<int>(std::min<std::int64_t>(counting ? limits_.instruction_budget : 1000, 1000));
  lua_sethook(state_, &LuaState::count_hook, LUA_MASKCOUNT, period_);
}

double LuaState::instructions_left() const {
  if (limits_.instruction_budget <= 0) return std::numeric_limits<double>::infinity();
  return static_cast<double>(std::max<std::int64_t>(remaining_, 0));
}

void LuaState::raise_stop(lua_State* state, LuaStop why, const char* what, int level) {
  // Once stopped, fail at every instruction so that a script cannot catch the error with
  // pcall and carry on.
  if (stop_ == LuaStop::none) {
    stop_ = why;
    lua_sethook(state, &LuaState::count_hook, LUA_MASKCOUNT, 1);
  }
  luaL_where(state, level);  // 0 in a hook: the Lua function being run; 1 in a C function: its caller
  switch (stop_) {
    case LuaStop::wall_clock:
      lua_pushfstring(state, "wall-clock limit of %f s exceeded", limits_.wall_clock_seconds);
      break;
    case LuaStop::interrupt: lua_pushstring(state, "interrupted (SIGINT/SIGTERM) while Lua ran"); break;
    default:
      lua_pushfstring(state, "instruction budget of %I exceeded", static_cast<lua_Integer>(limits_.instruction_budget));
      break;
  }
  if (what) lua_pushfstring(state, " (%s)", what);
  lua_concat(state, what ? 3 : 2);
  lua_error(state);
  std::abort();  // lua_error does not return
}

void LuaState::count_hook(lua_State* state, lua_Debug*) {
  LuaState& self = of(state);
  if (self.stop_ != LuaStop::none) self.raise_stop(state, self.stop_, nullptr, 0);
  self.remaining_ -= self.period_;
  if (self.remaining_ < 0) self.raise_stop(state, LuaStop::budget, nullptr, 0);
  if (self.limits_.interrupt && self.limits_.interrupt->load(std::memory_order_relaxed))
    self.raise_stop(state, LuaStop::interrupt, nullptr, 0);
  if (self.limits_.wall_clock_seconds > 0 && std::chrono::steady_clock::now() > self.deadline_)
    self.raise_stop(state, LuaStop::wall_clock, nullptr, 0);
}

void LuaState::charge(lua_State* state, double instructions, const char* what) {
  if (stop_ != LuaStop::none) raise_stop(state, stop_, what, 1);
  if (limits_.instruction_budget <= 0) return;
  if (!(instructions <= static_cast<double>(remaining_))) raise_stop(state, LuaStop::budget, what, 1);
  remaining_ -= static_cast<std::int64_t>(instructions);
}

void* LuaState::allocate(void* opaque, void* block, std::size_t old_size, std::size_t new_size) {
  LuaState& self = *static_cast<LuaState*>(opaque);
  if (!block) old_size = 0;  // then old_size holds the kind of object, not a size
  if (new_size == 0) {
    std::free(block);
    self.in_use_ -= old_size;
    return nullptr;
  }
  const bool grows = new_size > old_size;
  if (grows && !self.closing_ && self.capped_ > 0 && self.limits_.memory_cap > 0 &&
      self.in_use_ + (new_size - old_size) > self.limits_.memory_cap) {
    self.note_refusal();
    return nullptr;  // Lua collects garbage and retries once, then raises a memory error
  }
  void* grown = std::realloc(block, new_size);
  if (grown) self.in_use_ = self.in_use_ - old_size + new_size;
  return grown;
}

void LuaState::note_refusal() {
  memory_refused_ = true;
  if (!state_ || !memory_refused_at_.empty()) return;
  // Reading the call stack does not allocate; find the innermost Lua function.
  lua_Debug debug;
  for (int level = 0; level < 20 && lua_getstack(state_, level, &debug); ++level) {
    if (lua_getinfo(state_, "Sl", &debug) && debug.currentline > 0) {
      memory_refused_at_ = std::string(debug.short_src) + ":" + std::to_string(debug.currentline);
      return;
    }
  }
}

void LuaState::add_source(std::string path) {
  if (std::find(sources_.begin(), sources_.end(), path) == sources_.end()) sources_.push_back(std::move(path));
}

std::string LuaState::resolve_source(std::string_view short_src) const {
  if (!short_src.starts_with("...")) return std::string(short_src);
  const std::string_view tail = short_src.substr(3);
  for (const std::string& source : sources_) {
    if (source.size() >= tail.size() && std::string_view(source).substr(source.size() - tail.size()) == tail) {
      return source;
    }
  }
  return std::string(short_src);
}

}  // namespace horde
