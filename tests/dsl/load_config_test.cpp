// The front door: file + overrides in, resolved spec + every error + files used out.
#include "dsl/load_config.h"

#include <gtest/gtest.h>
#include <lua.hpp>

#include "dsl/lua/lua_function.h"
#include "dsl/lua/protected_call.h"
#include "tests/dsl/fake_registries.h"

namespace horde {
namespace {

// Calls a Lua function value with the state table {key = value}; returns its number.
double call(const Spec& function, const char* key, double value) {
  const LuaFunction& f = *function.as_function();
  lua_State* L = f.state->get();
  f.push(L);
  lua_newtable(L);
  lua_pushnumber(L, value);
  lua_setfield(L, -2, key);
  EXPECT_FALSE(protected_call(*f.state, 1, 1));
  const double result = lua_tonumber(L, -1);
  lua_pop(L, 1);
  return result;
}

TEST(LoadConfig, InlineLuaFunctionsAreCompiledAndCallable) {
  LoadedConfig loaded = load_config("tests/dsl/data/minimal.yaml", {}, testing::fake_options());
  ASSERT_TRUE(loaded.ok()) << loaded.diagnostics.report();
  EXPECT_EQ(loaded.files, std::vector<std::string>{"tests/dsl/data/minimal.yaml"});
  ASSERT_NE(loaded.lua, nullptr);
  const Spec& progress = *loaded.spec.find("signals")->find("progress");
  ASSERT_TRUE(progress.is_function());
  EXPECT_DOUBLE_EQ(call(progress, "ball_dx", 0.25), 0.24);
  EXPECT_EQ(progress.as_function()->identity, "lua:function(s) return s.ball_dx - 0.01 end");
}

TEST(LoadConfig, LuaFileFunctionsAreLoadedOnceAndListedAsFilesUsed) {
  LoadedConfig loaded = load_config("tests/dsl/data/lua_functions.yaml", {}, testing::fake_options());
  ASSERT_TRUE(loaded.ok()) << loaded.diagnostics.report();
  EXPECT_EQ(loaded.files, (std::vector<std::string>{"tests/dsl/data/lua_functions.yaml", "tests/dsl/data/rewards.lua"}));
  EXPECT_DOUBLE_EQ(call(*loaded.spec.find("signals")->find("progress"), "ball_dx", 0.5), 0.49);
  const Spec& r = *loaded.spec.find("demons")->items()[0].find("question")->find("r");
  EXPECT_DOUBLE_EQ(call(r, "goal", 1.0), 100.0);
  EXPECT_EQ(r.as_function()->defined_at.str(), "tests/dsl/data/rewards.lua:8");
}

TEST(LoadConfig, MissingLuaFunctionsAndFilesAreReported) {
  LoadedConfig loaded = load_config("tests/dsl/data/lua_functions.yaml",
                                    {"signals.progress={file: rewards.lua, function: progres}",
                                     "demons.goal.question.r={file: nope.lua, function: f}"},
                                    testing::fake_options());
  EXPECT_EQ(loaded.diagnostics.report(),
            "override #1 `signals.progress={file: rewards.lua, function: progres}`: error: signals.progress: no function "
            "'progres' in tests/dsl/data/rewards.lua\n"
            "  note: did you mean 'progress'?\n"
            "override #2 `demons.goal.question.r={file: nope.lua, function: f}`: error: demons.goal.question.r: cannot "
            "read 'tests/dsl/data/nope.lua': no such file\n"
            "2 errors\n");
}

TEST(LoadConfig, LuaConfigWithFiveHundredDemonsValidates) {
  LoadedConfig loaded = load_config("tests/dsl/data/generated.lua", {"demons[sensor3/g2/left].answer.lambda=0.5"},
                                    testing::fake_options());
  ASSERT_TRUE(loaded.ok()) << loaded.diagnostics.report();
  EXPECT_EQ(loaded.files, std::vector<std::string>{"tests/dsl/data/generated.lua"});
  const Spec& demons = *loaded.spec.find("demons");
  ASSERT_EQ(demons.items().size(), 500u);
  EXPECT_EQ(loaded.spec.find("run")->find("steps")->as_int(), 10000);  // 1e4 from Lua, a whole number
  const Spec* changed = loaded.spec.at(*KeyPath::parse("demons[sensor3/g2/left].answer.lambda", nullptr));
  ASSERT_NE(changed, nullptr);
  EXPECT_DOUBLE_EQ(changed->as_number(), 0.5);
  EXPECT_DOUBLE_EQ(call(*demons.items()[0].find("question")->find("r"), "sensor1", 3.0), 3.0);
}

TEST(LoadConfig, ComposesYamlAndLuaEitherWay) {
  LoadedConfig on_lua = load_config("tests/dsl/data/with_lua_base.yaml", {}, testing::fake_options());
  ASSERT_TRUE(on_lua.ok()) << on_lua.diagnostics.report();
  EXPECT_EQ(on_lua.spec.find("run")->find("seed")->as_int(), 11);
  EXPECT_EQ(on_lua.files, (std::vector<std::string>{"tests/dsl/data/with_lua_base.yaml", "tests/dsl/data/generated.lua"}));

  LoadedConfig on_yaml = load_config("tests/dsl/data/lua_includes.lua", {}, testing::fake_options());
  ASSERT_TRUE(on_yaml.ok()) << on_yaml.diagnostics.report();
  EXPECT_EQ(on_yaml.spec.find("run")->find("seed")->as_int(), 5);
  EXPECT_EQ(on_yaml.spec.find("demons")->items().size(), 2u);
  EXPECT_EQ(on_yaml.files, (std::vector<std::string>{"tests/dsl/data/lua_includes.lua", "tests/dsl/data/base.yaml"}));
}

TEST(LoadConfig, TemplatesDeclareAFamilyOnceAndOverridesReachIt) {
  LoadedConfig loaded = load_config("tests/dsl/data/family.yaml",
                                    {"templates.nexting.answer.lambda=0.7", "demons.n2.answer.lambda=0.3"},
                                    testing::fake_options());
  ASSERT_TRUE(loaded.ok()) << loaded.diagnostics.report();
  EXPECT_EQ(loaded.spec.find("templates"), nullptr);
  const Spec& demons = *loaded.spec.find("demons");
  ASSERT_EQ(demons.items().size(), 4u);  // a, b from base.yaml, then n1, n2
  const Spec& n1 = *demons.find_named("n1");
  EXPECT_EQ(n1.find("use"), nullptr);
  EXPECT_DOUBLE_EQ(n1.find("question")->find("gamma")->as_number(), 0.5);
  EXPECT_DOUBLE_EQ(n1.find("answer")->find("lambda")->as_number(), 0.7);
  EXPECT_DOUBLE_EQ(demons.find_named("n2")->find("answer")->find("lambda")->as_number(), 0.3);
  EXPECT_DOUBLE_EQ(n1.find("learner")->find("alpha")->as_number(), 0.1);
}

TEST(LoadConfig, DefaultedKeysCanBeSetWithoutPlus) {
  LoadedConfig loaded = load_config("tests/dsl/data/lua_functions.yaml", {"run.seed=4", "run.log.interval=10"},
                                    testing::fake_options());
  ASSERT_TRUE(loaded.ok()) << loaded.diagnostics.report();
  EXPECT_EQ(loaded.spec.find("run")->find("seed")->as_int(), 4);
  EXPECT_EQ(loaded.spec.find("run")->find("log")->find("interval")->as_int(), 10);
  EXPECT_EQ(loaded.spec.find("run")->find("steps")->as_int(), 100000);
}

TEST(LoadConfig, WithoutRegistriesOnlyTheShapeIsChecked) {
  LoadedConfig loaded = load_config("tests/dsl/data/minimal.yaml", {}, LoadOptions{});
  ASSERT_TRUE(loaded.ok()) << loaded.diagnostics.report();
  // Parameters of unchecked types are kept as written, with no defaults.
  EXPECT_EQ(loaded.spec.find("environment")->find("states"), nullptr);
}

TEST(LoadConfig, MissingRootFileIsReported) {
  LoadedConfig loaded = load_config("tests/dsl/data/nothing_here.yaml", {}, testing::fake_options());
  EXPECT_EQ(loaded.diagnostics.report(),
            "tests/dsl/data/nothing_here.yaml: error: cannot read 'tests/dsl/data/nothing_here.yaml': no such file\n"
            "1 error\n");
  EXPECT_TRUE(loaded.files.empty());
}

}  // namespace
}  // namespace horde
