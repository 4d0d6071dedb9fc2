// A runaway script stops with a clear error: the instruction budget (count hook) and the
// memory cap (custom allocator).
#include "dsl/lua/lua_state.h"

#include <gtest/gtest.h>
#include <lua.hpp>

#include "dsl/lua/bounded_library.h"
#include "dsl/lua/lua_context.h"
#include "dsl/lua_loader.h"

namespace horde {
namespace {

TEST(LuaLimits, InstructionBudgetStopsARunawayLoopWithATraceback) {
  LuaContext lua(LuaLimits{100'000, std::size_t{16} << 20});
  Diagnostics diagnostics;
  EXPECT_FALSE(load_lua_file("tests/dsl/data/lua_budget.lua", lua, diagnostics));
  EXPECT_EQ(diagnostics.report(),
            "tests/dsl/data/lua_budget.lua:4: error: instruction budget of 100000 exceeded\n"
            "  note: Lua traceback:\n"
            "      tests/dsl/data/lua_budget.lua:4: in main chunk\n"
            "1 error\n");
}

TEST(LuaLimits, ExhaustedBudgetCannotBeCaughtByPcall) {
  LuaContext lua(LuaLimits{50'000, std::size_t{16} << 20});
  Diagnostics diagnostics;
  EXPECT_FALSE(lua.run_file_chunk("while true do pcall(function() while true do end end) end", "t.lua", diagnostics));
  ASSERT_EQ(diagnostics.all().size(), 1u);
  EXPECT_EQ(diagnostics.all()[0].message, "instruction budget of 50000 exceeded");
}

TEST(LuaLimits, BudgetIsPerCall) {
  LuaContext lua(LuaLimits{200'000, std::size_t{16} << 20});
  Diagnostics diagnostics;
  // Each chunk uses about half the budget: fine one after the other.
  for (int i = 0; i < 5; ++i) {
    ASSERT_TRUE(lua.run_file_chunk("local n = 0 for i = 1, 25000 do n = n + i end return n", "t.lua", diagnostics))
        << diagnostics.report();
    lua_pop(lua.state()->get(), 1);
  }
}

TEST(LuaLimits, MemoryCapStopsAGrowingScript) {
  LuaContext lua(LuaLimits{0, std::size_t{8} << 20});
  Diagnostics diagnostics;
  EXPECT_FALSE(load_lua_file("tests/dsl/data/lua_memory.lua", lua, diagnostics));
  EXPECT_EQ(diagnostics.report(), "tests/dsl/data/lua_memory.lua:4: error: memory cap of 8 MiB exceeded\n1 error\n");
  EXPECT_LE(lua.state()->memory_in_use(), std::size_t{8} << 20);
}

TEST(LuaLimits, OneHugeAllocationIsRefused) {
  LuaContext lua(LuaLimits{0, std::size_t{4} << 20});
  Diagnostics diagnostics;
  EXPECT_FALSE(lua.run_file_chunk("local s = string.rep('x', 64 * 1024 * 1024)", "t.lua", diagnostics));
  EXPECT_EQ(diagnostics.report(), "t.lua:1: error: memory cap of 4 MiB exceeded\n1 error\n");
  // The state is still usable after the refusal.
  EXPECT_TRUE(lua.run_file_chunk("return 1", "t.lua", diagnostics));
}

// Issue 23, Hangs: C library calls the count hook cannot see are charged before they run.
TEST(LuaLimits, BacktrackingPatternIsRefusedBeforeItRuns) {
  LuaContext lua(LuaLimits{1'000'000, std::size_t{16} << 20});
  Diagnostics diagnostics;
  EXPECT_FALSE(lua.run_file_chunk("local s = ('a'):rep(5000)\nreturn s:find('a-a-a-b')", "t.lua", diagnostics));
  ASSERT_EQ(diagnostics.all().size(), 1u);
  EXPECT_EQ(diagnostics.all()[0].location.str(), "t.lua:2");
  EXPECT_EQ(diagnostics.all()[0].message,
            "instruction budget of 1000000 exceeded (string.find: this pattern on 5000 bytes may take 5e+15 steps)");
}

TEST(LuaLimits, EverydayPatternsStillWork) {
  LuaContext lua(LuaLimits{1'000'000, std::size_t{16} << 20});
  Diagnostics diagnostics;
  ASSERT_TRUE(lua.run_file_chunk(
      "local s = ('ball.x '):rep(1000)\n"
      "local n = select(2, s:gsub('%.', '_'))\n"
      "local a, b = ('agent12_role3'):match('^(%a+)(%d+)_')\n"
      "return n .. ',' .. a .. ',' .. b .. ',' .. table.concat({1, 2, 3}, '+')",
      "t.lua", diagnostics))
      << diagnostics.report();
  EXPECT_STREQ(lua_tostring(lua.state()->get(), -1), "1000,agent,12,1+2+3");
}

TEST(LuaLimits, PatternStepsBound) {
  EXPECT_EQ(pattern_steps(9, "abc", true), 10.0 * 4);             // no repetition: start positions x length
  EXPECT_EQ(pattern_steps(9, "^abc", true), 10.0 * 5);            // anchored: one start
  EXPECT_EQ(pattern_steps(9, "%s+", true), 10.0 * 4);             // a last repetition never backtracks
  EXPECT_EQ(pattern_steps(9, "a.-b", true), 100.0 * 5);           // one backtracking repetition
  EXPECT_EQ(pattern_steps(9, "a?b", true), 10.0 * 2 * 4);         // an optional item doubles
  EXPECT_EQ(pattern_steps(9, "^abc", false), 10.0 * 5);  // gmatch: '^' is a character
}

TEST(LuaLimits, StringRepAndTableMoveAreCharged) {
  LuaContext lua(LuaLimits{1'000'000, std::size_t{16} << 20});
  Diagnostics diagnostics;
  EXPECT_FALSE(lua.run_file_chunk("local s = string.rep('ab', 1e9)", "t.lua", diagnostics));
  EXPECT_FALSE(lua.run_file_chunk("table.move({1}, 1, 1e12, 1)", "t.lua", diagnostics));
  ASSERT_EQ(diagnostics.all().size(), 2u);
  EXPECT_EQ(diagnostics.all()[0].message, "instruction budget of 1000000 exceeded (string.rep: 2e+09 bytes)");
  EXPECT_EQ(diagnostics.all()[1].message, "instruction budget of 1000000 exceeded (table.move: 1e+12 elements)");
}

// Issue 23, Hangs: Lua runs __gc with the hook off; the sandbox refuses finalisers.
TEST(LuaLimits, FinalisersAreRefused) {
  LuaContext lua(LuaLimits{1'000'000, std::size_t{16} << 20});
  Diagnostics diagnostics;
  EXPECT_FALSE(lua.run_file_chunk("setmetatable({}, {__gc = function() while true do end end})", "t.lua", diagnostics));
  ASSERT_EQ(diagnostics.all().size(), 1u);
  EXPECT_EQ(diagnostics.all()[0].message,
            "Lua error: __gc finalisers are not available in the Horde sandbox (they would run outside the instruction "
            "budget)");
  // Other metatables still work.
  EXPECT_TRUE(lua.run_file_chunk("return setmetatable({}, {__index = function() return 7 end}).x", "t.lua", diagnostics));
  EXPECT_EQ(lua_tointeger(lua.state()->get(), -1), 7);
}

// Issue 23, Hangs: a looping message handler; and xpcall still handles ordinary errors.
TEST(LuaLimits, XpcallHandlerRunsUnderTheBudget) {
  LuaContext lua(LuaLimits{100'000, std::size_t{16} << 20});
  Diagnostics diagnostics;
  EXPECT_FALSE(lua.run_file_chunk("xpcall(function() error('x') end, function() while true do end end)", "t.lua",
                                  diagnostics));
  EXPECT_FALSE(lua.run_file_chunk("xpcall(function() while true do end end, function() while true do end end)",
                                  "t.lua", diagnostics));
  ASSERT_EQ(diagnostics.all().size(), 2u);
  EXPECT_EQ(diagnostics.all()[0].message, "instruction budget of 100000 exceeded");
  EXPECT_EQ(diagnostics.all()[1].message, "instruction budget of 100000 exceeded");
  ASSERT_TRUE(lua.run_file_chunk(
      "local ok, m = xpcall(function(a) error('bad ' .. a, 0) end, function(e) return 'handled ' .. e end, 'input')\n"
      "local ok2, v = xpcall(function(a, b) return a + b end, print, 2, 3)\n"
      "return tostring(ok) .. ' ' .. m .. ' ' .. tostring(ok2) .. ' ' .. v",
      "t.lua", diagnostics));
  EXPECT_STREQ(lua_tostring(lua.state()->get(), -1), "false handled bad input true 5");
}

// The wall-clock guard stops work the instruction count undercounts (each instruction a big copy).
TEST(LuaLimits, WallClockLimitStopsSlowInstructions) {
  LuaLimits limits{0, std::size_t{64} << 20};
  limits.wall_clock_seconds = 0.2;
  LuaContext lua(limits);
  Diagnostics diagnostics;
  EXPECT_FALSE(lua.run_file_chunk("local s = ('x'):rep(1e6) while true do local t = s .. 'y' end", "t.lua", diagnostics));
  ASSERT_EQ(diagnostics.all().size(), 1u);
  EXPECT_EQ(diagnostics.all()[0].message, "wall-clock limit of 0.2 s exceeded");
}

// Ctrl-C while Lua runs: the interrupt flag stops it at the next hook.
TEST(LuaLimits, InterruptStopsRunningLua) {
  std::atomic<bool> interrupt{true};
  LuaLimits limits{0, std::size_t{16} << 20};
  limits.interrupt = &interrupt;
  LuaContext lua(limits);
  Diagnostics diagnostics;
  EXPECT_FALSE(lua.run_file_chunk("while true do pcall(function() while true do end end) end", "t.lua", diagnostics));
  ASSERT_EQ(diagnostics.all().size(), 1u);
  EXPECT_EQ(diagnostics.all()[0].message, "interrupted (SIGINT/SIGTERM) while Lua ran");
}

}  // namespace
}  // namespace horde
