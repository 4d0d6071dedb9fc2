// Canonical printing: block YAML in schema order, shortest reals, round trips, provenance.
#include "dsl/canonical_yaml.h"

#include <gtest/gtest.h>

#include "dsl/load_config.h"
#include "dsl/yaml_loader.h"
#include "tests/dsl/fake_registries.h"

namespace horde {
namespace {

TEST(CanonicalYaml, PrintsBlockStyleWithFlowLeaves) {
  Diagnostics diagnostics;
  Spec spec = *load_yaml_text(
      "b: {x: 1, y: [1, 2.5, {z: true}]}\na: []\nc: {}\nd: 'true'\ne: ~\nf: [[1, 2], []]\ng: \"two\\nlines\"\n", "t.yaml",
      diagnostics);
  EXPECT_EQ(print_yaml(spec),
            "b:\n"
            "  x: 1\n"
            "  \"y\":\n"
            "    - 1\n"
            "    - 2.5\n"
            "    - z: true\n"
            "a: []\n"
            "c: {}\n"
            "d: \"true\"\n"
            "e: null\n"
            "f:\n"
            "  - - 1\n"
            "    - 2\n"
            "  - []\n"
            "g: \"two\\nlines\"\n");
  EXPECT_EQ(print_flow(spec), "{b: {x: 1, \"y\": [1, 2.5, {z: true}]}, a: [], c: {}, d: \"true\", e: null, "
                              "f: [[1, 2], []], g: \"two\\nlines\"}");
  // What is printed reads back as the same tree.
  Spec again = *load_yaml_text(print_yaml(spec), "again.yaml", diagnostics);
  EXPECT_TRUE(again.same_value(spec));
  EXPECT_FALSE(diagnostics.has_errors());
}

TEST(CanonicalYaml, ResolvedConfigIsCompleteAndInSchemaOrder) {
  const std::string text =
      "demons:\n"
      "  - answer: {features: tiles, behaviour: random}\n"
      "    question: {r: x, gamma: 1, target: random}\n"
      "    learner: {alpha: 1e-2, type: td}\n"
      "    name: p\n"
      "features: {tiles: {type: tile_coder}}\n"
      "policies: {random: {type: uniform}}\n"
      "environment: {type: random_walk}\n"
      "run: {steps: 10}\n";
  LoadedConfig loaded = load_config_text(text, "c.yaml", {}, testing::fake_options());
  ASSERT_TRUE(loaded.ok()) << loaded.diagnostics.report();
  EXPECT_EQ(print_yaml(loaded.spec),
            "environment:\n"
            "  type: random_walk\n"
            "  states: 7\n"
            "signals: {}\n"
            "features:\n"
            "  tiles:\n"
            "    type: tile_coder\n"
            "    tilings: 8\n"
            "policies:\n"
            "  random:\n"
            "    type: uniform\n"
            "demons:\n"
            "  - name: p\n"
            "    learner:\n"
            "      type: td\n"
            "      alpha: 0.01\n"
            "    question:\n"
            "      target: random\n"
            "      gamma: 1.0\n"
            "      r: x\n"
            "      z: 0.0\n"
            "    answer:\n"
            "      behaviour: random\n"
            "      interest: 1.0\n"
            "      features: tiles\n"
            "      lambda: 0.0\n"
            "run:\n"
            "  steps: 10\n"
            "  episodes: 0\n"
            "  seed: 0\n"
            "  threads: 1\n"
            "  log:\n"
            "    interval: 1000\n"
            "    metrics:\n"
            "      - prediction\n"
            "      - td_error\n"
            "      - ude\n"
            "    means: false\n"
            "  record:\n"
            "    folder: runs\n"
            "    trajectory: false\n"
            "    heartbeat: 10.0\n"
            "  checkpoint_every: 0\n"
            "  compare_with: none\n"
            "  bin_games: 20\n"
            "  plot: false\n");
}

TEST(CanonicalYaml, PrintLoadPrintIsTheIdentity) {
  for (const char* path : {"tests/dsl/data/minimal.yaml", "tests/dsl/data/child.yaml",
                           "tests/dsl/data/lua_functions.yaml"}) {
    LoadedConfig first = load_config(path, {"run.seed=4"}, testing::fake_options());
    ASSERT_TRUE(first.ok()) << first.diagnostics.report();
    const std::string printed = print_yaml(first.spec);
    // Printed next to the original, so that relative Lua file paths still resolve.
    LoadedConfig second = load_config_text(printed, "tests/dsl/data/printed.yaml", {}, testing::fake_options());
    ASSERT_TRUE(second.ok()) << path << "\n" << second.diagnostics.report() << printed;
    EXPECT_EQ(print_yaml(second.spec), printed) << path;
  }
}

TEST(CanonicalYaml, ProvenanceNamesTheOriginOfEveryValue) {
  LoadedConfig loaded = load_config("tests/dsl/data/child.yaml", {"demons.a.answer.lambda=0.25"}, testing::fake_options());
  ASSERT_TRUE(loaded.ok()) << loaded.diagnostics.report();
  const std::string text = print_yaml(loaded.spec, {true});
  for (const char* line : {
           "  type: random_walk  # tests/dsl/data/base.yaml:3:9\n",
           "  states: 9  # tests/dsl/data/middle.yaml:3:11\n",
           "  - name: a  # tests/dsl/data/base.yaml:10:11\n",
           "      lambda: 0.25  # override #1 `demons.a.answer.lambda=0.25`\n",
           "      lambda: 0.3  # tests/dsl/data/child.yaml:4:22\n",
           "      interest: 1.0  # default\n",
           "  seed: 3  # tests/dsl/data/child.yaml:10:9\n",
           "  steps: 100  # tests/dsl/data/base.yaml:19:10\n",
       }) {
    EXPECT_NE(text.find(line), std::string::npos) << "missing: " << line << "in:\n" << text;
  }
}

TEST(CanonicalYaml, LuaFunctionsPrintHowTheyWereWritten) {
  LoadedConfig yaml = load_config("tests/dsl/data/lua_functions.yaml", {}, testing::fake_options());
  ASSERT_TRUE(yaml.ok()) << yaml.diagnostics.report();
  const std::string text = print_yaml(yaml.spec, {true});
  EXPECT_NE(text.find("  progress: {file: rewards.lua, function: progress}  # tests/dsl/data/lua_functions.yaml:7:13\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("      r: {file: rewards.lua, function: goal_bonus}"), std::string::npos);

  LoadedConfig lua = load_config("tests/dsl/data/generated.lua", {}, testing::fake_options());
  ASSERT_TRUE(lua.ok()) << lua.diagnostics.report();
  const std::string printed = print_yaml(lua.spec, {true});
  EXPECT_NE(printed.find("      r: {lua_function: \"tests/dsl/data/generated.lua:12\"}  # tests/dsl/data/generated.lua:12 "
                         "(lua)\n"),
            std::string::npos);
  // A closure cannot be printed as code: reading the print back says so.
  LoadedConfig again = load_config_text(print_yaml(lua.spec), "tests/dsl/data/printed.yaml", {}, testing::fake_options());
  ASSERT_FALSE(again.ok());
  EXPECT_EQ(again.diagnostics.all()[0].str(),
            "tests/dsl/data/printed.yaml:26:10: error: demons.sensor1/g1/random.question.r: a Lua function printed from "
            "a Lua config cannot be read back; load the Lua config that defines it");
}

}  // namespace
}  // namespace horde
