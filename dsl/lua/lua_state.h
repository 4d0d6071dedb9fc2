// The owner of one lua_State: created with a custom allocator that enforces a memory cap
// and a count hook that enforces an instruction budget, a wall-clock limit and SIGINT,
// closed on destruction. Library functions that do unbounded work in C (string patterns,
// string.rep, table.concat) charge it to the same budget (dsl/lua/bounded_library.h).
// Every config load shares one state (kept alive by the Lua functions it produced).
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

struct lua_State;
struct lua_Debug;

namespace horde {

// Limits that stop a runaway script with a clear error instead of hanging or exhausting memory.
struct LuaLimits {
  std::int64_t instruction_budget = 100'000'000;   // VM instructions per call from C (<= 0: unlimited)
  std::size_t memory_cap = std::size_t{256} << 20;  // bytes the whole state may hold (0: unlimited)
  double wall_clock_seconds = 10.0;                  // seconds per call from C, a backstop (<= 0: unlimited)
  const std::atomic<bool>* interrupt = nullptr;      // when set and raised (SIGINT), running Lua stops
};

// Why running Lua was stopped from outside the script (none: it was not).
enum class LuaStop { none, budget, wall_clock, interrupt };

class LuaState {
 public:
  // A fresh state with no libraries opened; throws std::runtime_error if it cannot be created.
  explicit LuaState(LuaLimits limits = {});
  ~LuaState();
  LuaState(const LuaState&) = delete;
  LuaState& operator=(const LuaState&) = delete;

  lua_State* get() const { return state_; }
  const LuaLimits& limits() const { return limits_; }
  // The owner of a lua_State created by this class (stored in the state's extra space).
  static LuaState& of(lua_State* state);

  // Starts a fresh instruction budget and clock and clears the limit flags (before each call from C).
  void start_budget();
  // True when the budget, the clock or an interrupt stopped Lua since start_budget().
  bool budget_exceeded() const { return stop_ != LuaStop::none; }
  // What stopped Lua since start_budget().
  LuaStop stop() const { return stop_; }
  // Charges `instructions` of work done in C to the budget; raises the budget error (a Lua
  // error, so call it only from a C function running in Lua) when they do not fit.
  void charge(lua_State* state, double instructions, const char* what);
  // Instructions left in the current budget (infinity when unlimited).
  double instructions_left() const;
  // True when the memory cap refused an allocation since start_budget().
  bool memory_refused() const { return memory_refused_; }
  // "file:line" of the Lua code that was running when memory was refused ("" if unknown).
  const std::string& memory_refused_at() const { return memory_refused_at_; }
  // Bytes currently allocated by the state.
  std::size_t memory_in_use() const { return in_use_; }
  // The memory cap applies while Lua runs under protected_call or load_chunk (entered and
  // left by them); C++ code between calls allocates freely, since a refusal there would be
  // a Lua error outside any protected call, which aborts.
  void enter_capped() { ++capped_; }
  void leave_capped() { --capped_; }

  // Remembers the full name of a chunk, so that a name Lua shortened ("...ng/path.lua",
  // LUA_IDSIZE) can be mapped back by resolve_source().
  void add_source(std::string path);
  // The full path behind a Lua short_src (itself when it is not a shortened known path).
  std::string resolve_source(std::string_view short_src) const;

 private:
  static void* allocate(void* self, void* block, std::size_t old_size, std::size_t new_size);
  static void count_hook(lua_State* state, lua_Debug* debug);
  // The stop error (raised again at every instruction from now on), located at stack `level`.
  [[noreturn]] void raise_stop(lua_State* state, LuaStop why, const char* what, int level);
  void note_refusal();  // records where the refused allocation happened

  LuaLimits limits_;
  lua_State* state_ = nullptr;
  std::size_t in_use_ = 0;
  std::int64_t remaining_ = 0;  // instructions left in the current budget
  int period_ = 1;              // instructions between two hook calls
  LuaStop stop_ = LuaStop::none;
  std::chrono::steady_clock::time_point deadline_;  // end of the wall-clock limit of the current call
  bool memory_refused_ = false;
  bool closing_ = false;        // lua_close only frees: never refuse then
  int capped_ = 0;              // protected calls running: the cap applies only inside them
  std::string memory_refused_at_;
  std::vector<std::string> sources_;
};

}  // namespace horde
