// Key-by-key diffs: changed, added and removed values; demons matched by name.
#include "dsl/spec_diff.h"

#include <gtest/gtest.h>

#include "dsl/load_config.h"
#include "dsl/yaml_loader.h"
#include "tests/dsl/fake_registries.h"

namespace horde {
namespace {

Spec yaml(const std::string& text) {
  Diagnostics diagnostics;
  return *load_yaml_text(text, "d.yaml", diagnostics);
}

TEST(SpecDiff, ListsChangedAddedAndRemovedKeys) {
  const Spec a = yaml("run: {seed: 1, steps: 10}\nlist: [1, 2, 3]\nold: x\n");
  const Spec b = yaml("run: {seed: 2, steps: 10, threads: 4}\nlist: [1, 5]\nnew: {k: [1]}\n");
  EXPECT_EQ(diff_specs(a, b), (std::vector<std::string>{
                                  "~ run.seed: 1 -> 2",
                                  "+ run.threads: 4",
                                  "~ list[1]: 2 -> 5",
                                  "- list[2]: 3",
                                  "- old: x",
                                  "+ new: {k: [1]}",
                              }));
  EXPECT_TRUE(diff_specs(a, a).empty());
}

TEST(SpecDiff, MatchesDemonsByNameAndTreatsOneAndOnePointZeroAsEqual) {
  const Spec a = yaml("demons: [{name: p, gamma: 1}, {name: q, gamma: 0.5}]\n");
  const Spec b = yaml("demons: [{name: r, gamma: 0.1}, {name: p, gamma: 1.0}, {name: q, gamma: 0.8}]\n");
  EXPECT_EQ(diff_specs(a, b), (std::vector<std::string>{
                                  "~ demons.q.gamma: 0.5 -> 0.8",
                                  "+ demons.r: {name: r, gamma: 0.1}",
                              }));
}

TEST(SpecDiff, ComparesTwoResolvedConfigs) {
  const LoadOptions options = testing::fake_options();
  LoadedConfig base = load_config("tests/dsl/data/minimal.yaml", {}, options);
  LoadedConfig ablation = load_config("tests/dsl/data/minimal.yaml",
                                      {"demons.pred.answer.lambda=0.4", "run.seed=8", "~demons.role",
                                       "++signals.progress={lua: 'function(s) return s.x end'}"},
                                      options);
  ASSERT_TRUE(base.ok() && ablation.ok()) << ablation.diagnostics.report();
  const std::vector<std::string> lines = diff_specs(base.spec, ablation.spec);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "~ signals.progress: {lua: function(s) return s.ball_dx - 0.01 end} -> "
                      "{lua: function(s) return s.x end}");
  EXPECT_EQ(lines[1], "~ demons.pred.answer.lambda: 0.8 -> 0.4");
  EXPECT_EQ(lines[2].substr(0, 40), "- demons.role: {name: role, learner: {ty");
  EXPECT_EQ(lines[3], "~ run.seed: 7 -> 8");
}

}  // namespace
}  // namespace horde
