// The sandbox: no os, io, debug, package, require, dofile, loadfile, collectgarbage; text-only
// load; a fixed pairs() order; an explicit math.randomseed.
#include "dsl/lua/sandbox.h"

#include <gtest/gtest.h>
#include <lua.hpp>

#include "dsl/lua/lua_context.h"
#include "dsl/lua/protected_call.h"
#include "dsl/lua_loader.h"

namespace horde {
namespace {

// Runs `code` in a fresh sandboxed context; returns the report ("" when it ran).
std::string run(const std::string& code, std::string* result = nullptr) {
  LuaContext lua;
  Diagnostics diagnostics;
  if (lua.run_file_chunk(code, "t.lua", diagnostics)) {
    lua_State* L = lua.state()->get();
    if (result && lua_isstring(L, -1)) *result = lua_tostring(L, -1);
    lua_pop(L, 1);
  }
  return diagnostics.report();
}

TEST(LuaSandbox, UnsafeLibrariesFailWithAClearMessage) {
  const std::string allowed =
      "the Horde Lua sandbox allows only the string, table, math and utf8 libraries and the safe base functions";
  EXPECT_EQ(run("return os.time()"), "t.lua:1: error: Lua error: 'os.time' is not available: " + allowed +
                                         "\n  note: Lua traceback:\n      [C]: in metamethod 'index'\n"
                                         "      t.lua:1: in main chunk\n1 error\n");
  EXPECT_NE(run("local f = io.open('x')").find("'io.open' is not available"), std::string::npos);
  EXPECT_NE(run("\nrequire('socket')").find("t.lua:2: error: Lua error: 'require' is not available"),
            std::string::npos);
  EXPECT_NE(run("dofile('x.lua')").find("'dofile' is not available"), std::string::npos);
  EXPECT_NE(run("loadfile('x.lua')").find("'loadfile' is not available"), std::string::npos);
  EXPECT_NE(run("collectgarbage('stop')").find("'collectgarbage' is not available"), std::string::npos);
  EXPECT_NE(run("debug.sethook()").find("'debug.sethook' is not available"), std::string::npos);
  EXPECT_NE(run("package.loadlib('x', 'y')").find("'package.loadlib' is not available"), std::string::npos);
  std::string type;
  EXPECT_EQ(run("return type(string.dump)", &type), "");
  EXPECT_EQ(type, "nil");
}

TEST(LuaSandbox, SafeLibrariesWork) {
  std::string result;
  EXPECT_EQ(run("return string.format('%d-%s', math.floor(2.7), table.concat({'a', 'b'}, ','))", &result), "");
  EXPECT_EQ(result, "2-a,b");
  EXPECT_EQ(run("return tostring(utf8.len('γλ'))", &result), "");
  EXPECT_EQ(result, "2");
}

TEST(LuaSandbox, LoadAcceptsTextOnly) {
  std::string result;
  EXPECT_EQ(run("return load('return 1 + 2')() .. ''", &result), "");
  EXPECT_EQ(result, "3");
  EXPECT_NE(run("load(function() return nil end)").find("load: only strings of Lua source"), std::string::npos);
  EXPECT_EQ(run("local f, e = load('\\27Lua'); return e", &result), "");
  EXPECT_NE(result.find("attempt to load a binary chunk"), std::string::npos);
}

TEST(LuaSandbox, PairsVisitsKeysInAFixedOrder) {
  std::string result;
  EXPECT_EQ(run("local t = {zeta = 1, alpha = 2, [3] = 'c', [1] = 'a', mid = 3}\n"
                "local out = {}\n"
                "for k, v in pairs(t) do out[#out + 1] = tostring(k) end\n"
                "return table.concat(out, ' ')",
                &result),
            "");
  EXPECT_EQ(result, "1 3 alpha mid zeta");
}

TEST(LuaSandbox, RandomNumbersAreReproducible) {
  std::string first, second;
  EXPECT_EQ(run("return tostring(math.random(1, 1000000))", &first), "");
  EXPECT_EQ(run("return tostring(math.random(1, 1000000))", &second), "");
  EXPECT_EQ(first, second);
  EXPECT_NE(run("math.randomseed()").find("math.randomseed needs an explicit seed"), std::string::npos);
  EXPECT_EQ(run("math.randomseed(5); return tostring(math.random(1, 1000000))", &first), "");
  EXPECT_EQ(run("math.randomseed(5); return tostring(math.random(1, 1000000))", &second), "");
  EXPECT_EQ(first, second);
}

TEST(LuaSandbox, EachChunkHasItsOwnGlobals) {
  LuaContext lua;
  Diagnostics diagnostics;
  ASSERT_TRUE(lua.run_file_chunk("leaked = 42; return leaked", "a.lua", diagnostics));
  ASSERT_TRUE(lua.run_file_chunk("return leaked", "b.lua", diagnostics));
  EXPECT_TRUE(lua_isnil(lua.state()->get(), -1));
}

TEST(LuaSandbox, ConfigThatTouchesOsReportsTheFileLine) {
  LuaContext lua;
  Diagnostics diagnostics;
  EXPECT_FALSE(load_lua_file("tests/dsl/data/lua_sandbox_os.lua", lua, diagnostics));
  ASSERT_EQ(diagnostics.all().size(), 1u);
  EXPECT_EQ(diagnostics.all()[0].location.str(), "tests/dsl/data/lua_sandbox_os.lua:2");
  EXPECT_EQ(diagnostics.all()[0].message.substr(0, 37), "Lua error: 'os.time' is not available");
}

}  // namespace
}  // namespace horde
