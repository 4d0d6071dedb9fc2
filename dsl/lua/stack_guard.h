// Restores the Lua stack to its height at construction when the scope ends, so that no
// early return or error path leaves values behind.
#pragma once

#include <lua.hpp>

namespace horde {

class StackGuard {
 public:
  // Remembers the current height of `state`'s stack.
  explicit StackGuard(lua_State* state) : state_(state), top_(lua_gettop(state)) {}
  ~StackGuard() { lua_settop(state_, top_); }
  StackGuard(const StackGuard&) = delete;
  StackGuard& operator=(const StackGuard&) = delete;

  // The height to which the stack will be restored.
  int top() const { return top_; }

 private:
  lua_State* state_;
  int top_;
};

}  // namespace horde
