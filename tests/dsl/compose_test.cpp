// Composition: include: bases merged before the file's own values; cycles and missing files.
#include "dsl/compose.h"

#include <gtest/gtest.h>

#include "dsl/canonical_yaml.h"

namespace horde {
namespace {

struct Composed {
  std::optional<Spec> spec;
  Diagnostics diagnostics;
  std::vector<std::string> files;
};

Composed compose(const std::string& path) {
  Composed out;
  LuaContext lua;
  Composer composer(lua, out.diagnostics);
  out.spec = composer.compose(path);
  composer.add_include_notes(out.diagnostics);
  out.files = composer.files();
  return out;
}

TEST(Compose, LaterFilesOverrideEarlierOnesAndMapsMergeRecursively) {
  Composed c = compose("tests/dsl/data/child.yaml");
  ASSERT_TRUE(c.spec) << c.diagnostics.report();
  EXPECT_FALSE(c.diagnostics.has_errors()) << c.diagnostics.report();
  const Spec& spec = *c.spec;
  EXPECT_EQ(spec.find("include"), nullptr);
  // base: states 5, seed 1; middle: states 9, seed 2; child: seed 3.
  EXPECT_EQ(spec.find("environment")->find("type")->as_string(), "random_walk");
  EXPECT_EQ(spec.find("environment")->find("states")->as_int(), 9);
  EXPECT_EQ(spec.find("environment")->find("states")->location().str(), "tests/dsl/data/middle.yaml:3:11");
  EXPECT_EQ(spec.find("run")->find("seed")->as_int(), 3);
  EXPECT_EQ(spec.find("run")->find("steps")->as_int(), 100);
  EXPECT_EQ(c.files, (std::vector<std::string>{"tests/dsl/data/child.yaml", "tests/dsl/data/middle.yaml",
                                               "tests/dsl/data/base.yaml"}));
}

TEST(Compose, NamedListsMergeByNameOtherListsReplace) {
  Composed c = compose("tests/dsl/data/child.yaml");
  ASSERT_TRUE(c.spec);
  const Spec& demons = *c.spec->find("demons");
  ASSERT_EQ(demons.items().size(), 3u);  // a and b from base, c appended
  EXPECT_EQ(*demons.items()[0].element_name(), "a");
  EXPECT_EQ(*demons.items()[2].element_name(), "c");
  const Spec& b = demons.items()[1];
  EXPECT_DOUBLE_EQ(b.find("answer")->find("lambda")->as_number(), 0.3);  // added by child
  EXPECT_EQ(b.find("answer")->find("features")->as_string(), "tiles");  // kept from base
  EXPECT_DOUBLE_EQ(b.find("learner")->find("alpha")->as_number(), 0.2);
}

TEST(Compose, IncludeCycleIsReportedWithTheChain) {
  Composed c = compose("tests/dsl/data/cycle_a.yaml");
  EXPECT_EQ(c.diagnostics.report(),
            "tests/dsl/data/cycle_b.yaml:2:5: error: include[0]: include cycle: tests/dsl/data/cycle_a.yaml -> "
            "tests/dsl/data/cycle_b.yaml -> tests/dsl/data/cycle_a.yaml\n"
            "  note: included from tests/dsl/data/cycle_a.yaml:1:11\n"
            "1 error\n");
}

TEST(Compose, MissingIncludeIsReportedAtTheInclude) {
  Composed c = compose("tests/dsl/data/missing_include.yaml");
  EXPECT_EQ(c.diagnostics.report(),
            "tests/dsl/data/missing_include.yaml:3:5: error: include[1]: cannot include "
            "'tests/dsl/data/no_such_base.yaml': no such file\n"
            "1 error\n");
  ASSERT_TRUE(c.spec);  // the other base still loaded
  EXPECT_NE(c.spec->find("demons"), nullptr);
}

TEST(Compose, ALuaConfigCanBeABase) {
  Composed c = compose("tests/dsl/data/with_lua_base.yaml");
  ASSERT_TRUE(c.spec) << c.diagnostics.report();
  EXPECT_EQ(c.spec->find("demons")->items().size(), 500u);
  EXPECT_EQ(c.spec->find("run")->find("seed")->as_int(), 11);
  EXPECT_EQ(c.files, (std::vector<std::string>{"tests/dsl/data/with_lua_base.yaml", "tests/dsl/data/generated.lua"}));
}

TEST(Compose, RootMustBeAMap) {
  Diagnostics diagnostics;
  LuaContext lua;
  Composer composer(lua, diagnostics);
  EXPECT_FALSE(composer.compose_text("- 1\n- 2\n", "list.yaml"));
  EXPECT_EQ(diagnostics.report(),
            "list.yaml:1:1: error: a config must be a map of sections (environment, demons, ...), got a list\n"
            "1 error\n");
}

}  // namespace
}  // namespace horde
