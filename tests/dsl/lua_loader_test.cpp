// Lua configs: a returned table becomes a spec; functions stay callable; errors carry the
// Lua file:line and traceback.
#include "dsl/lua_loader.h"

#include <gtest/gtest.h>
#include <lua.hpp>

#include "dsl/lua/lua_function.h"
#include "dsl/lua/protected_call.h"

namespace horde {
namespace {

TEST(LuaLoader, ConvertsTablesListsAndScalars) {
  LuaContext lua;
  Diagnostics diagnostics;
  auto spec = load_lua_text("return {b = 1, a = {1.5, 'x', true}, c = {}, d = 2^53}", "t.lua", lua, diagnostics);
  ASSERT_TRUE(spec) << diagnostics.report();
  EXPECT_EQ(spec->keys(), (std::vector<std::string>{"a", "b", "c", "d"}));  // sorted: Lua tables have no order
  EXPECT_EQ(spec->find("b")->as_int(), 1);
  const Spec& list = *spec->find("a");
  ASSERT_TRUE(list.is_list());
  EXPECT_DOUBLE_EQ(list.items()[0].as_number(), 1.5);
  EXPECT_EQ(list.items()[1].as_string(), "x");
  EXPECT_TRUE(list.items()[2].as_bool());
  EXPECT_TRUE(spec->find("c")->is_map());
  EXPECT_TRUE(spec->find("d")->is_real());
  EXPECT_EQ(spec->location().str(), "t.lua");
}

TEST(LuaLoader, FunctionsStayCallableAndKnowWhereTheyAreDefined) {
  LuaContext lua;
  Diagnostics diagnostics;
  auto spec = load_lua_text("local k = 3\nreturn {r =\n  function(s) return s.x * k end}", "t.lua", lua, diagnostics);
  ASSERT_TRUE(spec) << diagnostics.report();
  const Spec& r = *spec->find("r");
  ASSERT_TRUE(r.is_function());
  EXPECT_EQ(r.location().str(), "t.lua:3");
  const LuaFunction& function = *r.as_function();
  lua_State* L = function.state->get();
  function.push(L);
  lua_newtable(L);
  lua_pushnumber(L, 2.0);
  lua_setfield(L, -2, "x");
  ASSERT_FALSE(protected_call(*function.state, 1, 1));
  EXPECT_DOUBLE_EQ(lua_tonumber(L, -1), 6.0);
  lua_pop(L, 1);
}

TEST(LuaLoader, RejectsTablesThatAreNeitherListsNorMaps) {
  LuaContext lua;
  Diagnostics diagnostics;
  EXPECT_FALSE(load_lua_text("return {a = {1, 2, x = 3}, b = {[1] = 1, [3] = 3}, c = {[true] = 1}}", "t.lua", lua,
                             diagnostics));
  EXPECT_EQ(diagnostics.report(),
            "t.lua: error: a: a table mixes list entries and named keys\n"
            "t.lua: error: b: a list table must have the keys 1..n without holes\n"
            "t.lua: error: c: table keys must be strings or list positions, not a boolean\n"
            "3 errors\n");
}

TEST(LuaLoader, RejectsSelfContainingTablesAndNonTables) {
  LuaContext lua;
  Diagnostics diagnostics;
  EXPECT_FALSE(load_lua_text("local t = {}; t.self = t; return t", "t.lua", lua, diagnostics));
  EXPECT_FALSE(load_lua_text("return 5", "u.lua", lua, diagnostics));
  EXPECT_EQ(diagnostics.report(),
            "t.lua: error: self: a table that contains itself\n"
            "u.lua: error: a Lua config must return a table, got number\n"
            "2 errors\n");
}

TEST(LuaLoader, HelpersRecordTheLineOfEachDemon) {
  LuaContext lua;
  Diagnostics diagnostics;
  auto spec = load_lua_file("tests/dsl/data/tagged.lua", lua, diagnostics);
  ASSERT_TRUE(spec) << diagnostics.report();
  const Spec& demons = *spec->find("demons");
  ASSERT_EQ(demons.items().size(), 3u);
  EXPECT_EQ(demons.items()[0].location().str(), "tests/dsl/data/tagged.lua:3");  // inside the helper function
  EXPECT_EQ(demons.items()[0].find("learner")->find("alpha")->location().str(), "tests/dsl/data/tagged.lua:3");
  EXPECT_EQ(demons.items()[2].location().str(), "tests/dsl/data/tagged.lua:18");
  EXPECT_EQ(demons.items()[2].find("question")->find("r")->location().str(), "tests/dsl/data/tagged.lua:19");
  EXPECT_EQ(spec->find("environment")->location().str(), "tests/dsl/data/tagged.lua");  // untagged: the file
}

TEST(LuaLoader, SyntaxErrorNamesTheFileAndLine) {
  LuaContext lua;
  Diagnostics diagnostics;
  EXPECT_FALSE(load_lua_file("tests/dsl/data/lua_syntax_error.lua", lua, diagnostics));
  EXPECT_EQ(diagnostics.report(),
            "tests/dsl/data/lua_syntax_error.lua:4: error: Lua syntax error: 'then' expected near 'return'\n1 error\n");
}

TEST(LuaLoader, RuntimeErrorNamesTheFileLineAndTraceback) {
  LuaContext lua;
  Diagnostics diagnostics;
  EXPECT_FALSE(load_lua_file("tests/dsl/data/lua_runtime_error.lua", lua, diagnostics));
  EXPECT_EQ(diagnostics.report(),
            "tests/dsl/data/lua_runtime_error.lua:3: error: Lua error: attempt to index a nil value (local 'sensor')\n"
            "  note: Lua traceback:\n"
            "      tests/dsl/data/lua_runtime_error.lua:3: in upvalue 'reward_of'\n"
            "      tests/dsl/data/lua_runtime_error.lua:7: in local 'build'\n"
            "      tests/dsl/data/lua_runtime_error.lua:11: in main chunk\n"
            "1 error\n");
}

TEST(LuaLoader, LongPathsShortenedByLuaAreMappedBack) {
  LuaContext lua;
  Diagnostics diagnostics;
  const std::string path = "a/very/long/folder/name/that/lua/would/shorten/in/its/messages/config.lua";
  EXPECT_FALSE(load_lua_text("\nerror('boom')", path, lua, diagnostics));
  ASSERT_EQ(diagnostics.all().size(), 1u);
  EXPECT_EQ(diagnostics.all()[0].location.str(), path + ":2");
  EXPECT_EQ(diagnostics.all()[0].message, "Lua error: boom");
}

TEST(LuaLoader, GeneratesFiveHundredDemonsWithLoops) {
  LuaContext lua;
  Diagnostics diagnostics;
  auto spec = load_lua_file("tests/dsl/data/generated.lua", lua, diagnostics);
  ASSERT_TRUE(spec) << diagnostics.report();
  const Spec& demons = *spec->find("demons");
  ASSERT_EQ(demons.items().size(), 500u);
  EXPECT_EQ(*demons.items()[0].element_name(), "sensor1/g1/random");
  EXPECT_EQ(*demons.items()[499].element_name(), "sensor25/g5/stay");
  EXPECT_EQ(demons.items()[7].location().str(), "tests/dsl/data/generated.lua:15");
  // Demons of one sensor share its reward function; different sensors do not.
  auto reward = [&](std::size_t i) { return demons.items()[i].find("question")->find("r")->as_function()->identity; };
  EXPECT_EQ(reward(0), reward(19));
  EXPECT_NE(reward(0), reward(20));
}

}  // namespace
}  // namespace horde
