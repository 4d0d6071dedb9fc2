// A runaway script stops with a clear error: the instruction budget (count hook) and the
// memory cap (custom allocator).
#include "dsl/lua/lua_state.h"

#include <gtest/gtest.h>
#include <lua.hpp>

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

}  // namespace
}  // namespace horde
