#include "dsl/yaml_loader.h"

#include <gtest/gtest.h>

namespace horde {
namespace {

TEST(YamlLoader, LocatesEveryNodeAndKeepsKeyOrder) {
  Diagnostics diagnostics;
  auto spec = load_yaml_text("zeta: 1\nalpha:\n  - 0.5\n  - {b: on, a: 'quoted'}\n", "t.yaml", diagnostics);
  ASSERT_TRUE(spec) << diagnostics.report();
  EXPECT_EQ(spec->keys(), (std::vector<std::string>{"zeta", "alpha"}));
  EXPECT_EQ(spec->location().str(), "t.yaml:1:1");
  EXPECT_EQ(spec->find_entry("alpha")->key_location.str(), "t.yaml:2:1");
  const Spec& list = *spec->find("alpha");
  EXPECT_EQ(list.items()[0].location().str(), "t.yaml:3:5");
  EXPECT_DOUBLE_EQ(list.items()[0].as_number(), 0.5);
  const Spec& map = list.items()[1];
  EXPECT_EQ(map.keys(), (std::vector<std::string>{"b", "a"}));
  EXPECT_EQ(map.find("b")->as_string(), "on");      // YAML 1.2: not a boolean
  EXPECT_EQ(map.find("a")->as_string(), "quoted");
  EXPECT_EQ(map.find("a")->location().str(), "t.yaml:4:16");
}

TEST(YamlLoader, QuotedScalarsStayStrings) {
  Diagnostics diagnostics;
  auto spec = load_yaml_text("a: \"1\"\nb: '0.5'\nc: 1\nd: !!str 2\n", "t.yaml", diagnostics);
  ASSERT_TRUE(spec);
  EXPECT_EQ(spec->find("a")->as_string(), "1");
  EXPECT_EQ(spec->find("b")->as_string(), "0.5");
  EXPECT_EQ(spec->find("c")->as_int(), 1);
  EXPECT_EQ(spec->find("d")->as_string(), "2");
}

TEST(YamlLoader, ImplicitNullIsLocatedAtItsKey) {
  Diagnostics diagnostics;
  auto spec = load_yaml_text("a:\nb: 2\n", "t.yaml", diagnostics);
  ASSERT_TRUE(spec);
  EXPECT_TRUE(spec->find("a")->is_null());
  EXPECT_EQ(spec->find("a")->location().str(), "t.yaml:1:1");
}

TEST(YamlLoader, BlockScalarIsLocatedAtItsFirstContentLine) {
  Diagnostics diagnostics;
  auto spec = load_yaml_text("r:\n  lua: |\n    function(s)\n      return s.x\n    end\n", "t.yaml", diagnostics);
  ASSERT_TRUE(spec);
  const Spec& lua = *spec->find("r")->find("lua");
  EXPECT_EQ(lua.as_string(), "function(s)\n  return s.x\nend\n");
  EXPECT_EQ(lua.location().str(), "t.yaml:3:5");
}

TEST(YamlLoader, ReportsSyntaxErrorsAtTheirPosition) {
  Diagnostics diagnostics;
  EXPECT_FALSE(load_yaml_text("a: [1,\nb: 2\n", "t.yaml", diagnostics));
  EXPECT_EQ(diagnostics.report(), "t.yaml:3:1: error: YAML syntax error: end of sequence flow not found\n1 error\n");
}

TEST(YamlLoader, ReportsDuplicateKeysWithTheFirstPosition) {
  Diagnostics diagnostics;
  auto spec = load_yaml_text("run:\n  seed: 1\n  seed: 2\n", "t.yaml", diagnostics);
  EXPECT_EQ(diagnostics.report(),
            "t.yaml:3:3: error: run.seed: duplicate key 'seed'\n"
            "  note: first set at t.yaml:2:3\n"
            "1 error\n");
}

TEST(YamlLoader, EmptyFileIsAnEmptyMap) {
  Diagnostics diagnostics;
  auto spec = load_yaml_text("# nothing\n", "t.yaml", diagnostics);
  ASSERT_TRUE(spec);
  EXPECT_TRUE(spec->is_map());
  EXPECT_TRUE(spec->entries().empty());
}

TEST(YamlLoader, MissingFileIsReported) {
  Diagnostics diagnostics;
  EXPECT_FALSE(load_yaml_file("tests/dsl/data/does_not_exist.yaml", diagnostics));
  EXPECT_EQ(diagnostics.report(),
            "tests/dsl/data/does_not_exist.yaml: error: cannot read 'tests/dsl/data/does_not_exist.yaml': no such file\n"
            "1 error\n");
}

TEST(YamlLoader, OverrideValuesAreYamlLocatedAtTheOverride) {
  Diagnostics diagnostics;
  const SourceLocation where = SourceLocation::in_override(1, "x=[1, {a: 2}]");
  auto value = parse_yaml_value("[1, {a: 2}]", where, diagnostics);
  ASSERT_TRUE(value);
  ASSERT_TRUE(value->is_list());
  EXPECT_EQ(value->items()[1].find("a")->as_int(), 2);
  EXPECT_EQ(value->items()[1].find("a")->location().str(), "override #1 `x=[1, {a: 2}]`");
  EXPECT_EQ(parse_yaml_value("", where, diagnostics)->as_string(), "");
  EXPECT_EQ(parse_yaml_value("hello", where, diagnostics)->as_string(), "hello");
  EXPECT_FALSE(parse_yaml_value("[1,", where, diagnostics));
  EXPECT_EQ(diagnostics.all().back().str(),
            "override #1 `x=[1, {a: 2}]`: error: cannot parse the value '[1,': end of sequence flow not found");
}

// Issue 23, Memory bombs: aliases expand at every use; the value budget stops them.
TEST(YamlLoader, AliasBombStopsAtTheValueBudget) {
  Diagnostics diagnostics;
  ConfigLimits limits;
  limits.values = 1000;
  const std::string bomb = "a: &a [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]\nb: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a, *a]\n"
                           "c: [*b, *b, *b, *b, *b, *b, *b, *b, *b, *b]\n";
  EXPECT_FALSE(load_yaml_text(bomb, "t.yaml", diagnostics, limits) && !diagnostics.has_errors());
  EXPECT_EQ(diagnostics.report(),
            "t.yaml:1:35: error: c[7][8][9]: the config expands to more than 1000 values (every use of a YAML alias "
            "counts); a config file may hold at most that many\n1 error\n");
  Diagnostics fine;
  limits.values = 1234;  // the root, a (1 + 10), b (1 + 10 * 11) and c (1 + 10 * 111): exactly the budget
  ASSERT_TRUE(load_yaml_text(bomb, "t.yaml", fine, limits));
  EXPECT_FALSE(fine.has_errors()) << fine.report();
}

// Issue 23, Smaller: YAML forbids tabs for indentation; say so.
TEST(YamlLoader, TabIndentationIsNamed) {
  Diagnostics diagnostics;
  EXPECT_FALSE(load_yaml_text("run:\n  steps: 1\n\tseed: 2\n", "t.yaml", diagnostics));
  EXPECT_EQ(diagnostics.report(),
            "t.yaml:3:1: error: YAML syntax error: a tab indents this line; YAML forbids tabs for indentation (indent "
            "with spaces)\n1 error\n");
}

// Issue 23, Smaller: tags on maps and lists were ignored.
TEST(YamlLoader, UnknownTagsOnCollectionsAreRefused) {
  Diagnostics diagnostics;
  load_yaml_text("a: !!python/object {x: 1}\nb: !pts [1]\nc: !!map {y: 2}\n", "t.yaml", diagnostics);
  EXPECT_EQ(diagnostics.report(),
            "t.yaml:1:4: error: a: unsupported YAML tag 'tag:yaml.org,2002:python/object' on a map (tags are not used "
            "by Horde configs)\n"
            "t.yaml:2:4: error: b: unsupported YAML tag '!pts' on a list (tags are not used by Horde configs)\n"
            "2 errors\n");
}

}  // namespace
}  // namespace horde
