// Sweep files (apps/horde/sweep_file.h): a good file's plan, and every kind of bad input
// rejected before anything runs with its FILE:LINE:COL message: a variant naming an unknown
// config key, parameter lists of the wrong type, a zip of unequal lengths, duplicate variant
// names, an empty seed list; through the binary, exit status 2 and no sweep folder.
#include "apps/horde/sweep_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "apps/horde/load_horde.h"
#include "apps/horde/sweep_plan.h"
#include "tests/apps/cli_helpers.h"

namespace horde {
namespace {

namespace fs = std::filesystem;

class SweepFile : public testing::TempFolderTest {
 protected:
  SweepFile() : TempFolderTest("sweep_file") {}

  // Writes `body` after a `base:` line naming the Mountain Car example; the file's path.
  std::string write(const std::string& body) {
    std::ofstream(file()) << "base: " << testing::config("mountain_car.yaml") << "\n" << body;
    return file();
  }

  // The report of loading and validating `body` ("" when it is fine).
  std::string problems(const std::string& body) {
    Diagnostics d;
    std::optional<SweepPlan> plan = load_sweep_file(write(body), d);
    if (plan) validate_plan(*plan, d);
    return d.report();
  }

  std::string file() const { return (dir_ / "sweep.yaml").string(); }  // the sweep file's path
};

TEST_F(SweepFile, GoodFileGivesVariantsSeedsAndMetrics) {
  Diagnostics d;
  const auto plan = load_sweep_file(write("overrides: [run.episodes=2]\n"
                                          "variants: {base: [], fast: [demons.drive.learner.alpha=0.2]}\n"
                                          "parameters:\n"
                                          "  demons.drive.answer.lambda: [0, 0.5]\n"
                                          "  demons.drive.learner.alpha: 'range(0.1,0.3,0.1)'\n"
                                          "expand: zip\n"
                                          "seeds: range(1,4)\n"
                                          "metrics: {mean_episode_steps: lower, series.mean_goal_difference: higher}\n"
                                          "baseline: fast\n"),
                                    d);
  ASSERT_TRUE(plan) << d.report();
  EXPECT_EQ(plan->base, testing::config("mountain_car.yaml"));
  EXPECT_EQ(plan->name, "sweep");
  std::vector<std::string> names;
  for (const auto& v : plan->variants) names.push_back(v.name);
  EXPECT_EQ(names, (std::vector<std::string>{"base", "fast", "lambda=0,alpha=0.1", "lambda=0.5,alpha=0.2"}));
  ASSERT_EQ(plan->variants[3].overrides.size(), 2u);
  EXPECT_EQ(plan->variants[3].overrides[0].text, "demons.drive.answer.lambda=0.5");
  EXPECT_EQ(plan->variants[3].overrides[0].where.str(), file() + ":5:35");
  EXPECT_EQ(plan->seeds, (std::vector<std::uint64_t>{1, 2, 3}));
  ASSERT_EQ(plan->metrics.size(), 2u);
  EXPECT_FALSE(plan->metrics[0].higher_is_better);
  EXPECT_TRUE(plan->metrics[1].higher_is_better);
  EXPECT_EQ(plan->baseline, "fast");
  EXPECT_EQ(plan_cells(*plan).size(), 12u);
  validate_plan(*plan, d);
  EXPECT_FALSE(d.has_errors()) << d.report();
}

TEST_F(SweepFile, VariantNamingAnUnknownKey) {
  EXPECT_EQ(problems("variants:\n"
                     "  slow: [demons.drive.answer.lamda=0.5]\n"
                     "seeds: [1]\n"),
            file() + ":3:10: error: demons.drive.answer.lamda: no such key to set (write '+demons.drive.answer.lamda=...' to add it)\n"
                    "  note: did you mean 'lambda'?\n"
                    "1 error\n");
}

TEST_F(SweepFile, ParameterListsOfTheWrongType) {
  EXPECT_EQ(problems("parameters:\n"
                     "  demons.drive.answer.lambda: {a: 1}\n"
                     "seeds: [1]\n"),
            file() + ":3:31: error: parameters[demons.drive.answer.lambda]: expected a non-empty list of values "
                    "(or 'range(a,b)', 'a,b,c'), got a map\n"
                    "1 error\n");
  EXPECT_EQ(problems("parameters:\n"
                     "  demons.drive.answer.lambda: [0, [0.5]]\n"
                     "seeds: [1]\n"),
            file() + ":3:35: error: demons.drive.answer.lambda: expected a number, a signal name, {type: ...}, "
                     "{lua: \"function(s) ... end\"} or {file: F.lua, function: NAME}, got a list\n"
                     "1 error\n");
}

TEST_F(SweepFile, ZipOfUnequalLengths) {
  EXPECT_EQ(problems("parameters:\n"
                     "  demons.drive.answer.lambda: [0, 0.5]\n"
                     "  demons.drive.learner.alpha: [0.1]\n"
                     "expand: zip\n"
                     "seeds: [1]\n"),
            file() + ":3:3: error: parameters: expand: zip needs lists of equal lengths, but demons.drive.answer.lambda has "
                    "2 values and demons.drive.learner.alpha has 1\n"
                    "1 error\n");
}

TEST_F(SweepFile, DuplicateVariantNames) {
  EXPECT_EQ(problems("variants:\n"
                     "  slow: [demons.drive.answer.lambda=0.5]\n"
                     "  slow: [demons.drive.answer.lambda=0.6]\n"
                     "seeds: [1]\n"),
            file() + ":4:3: error: variants.slow: duplicate key 'slow'\n"
                    "  note: first set at " + file() + ":3:3\n"
                    "1 error\n");
  EXPECT_EQ(problems("variants:\n"
                     "  lambda=0: [demons.drive.answer.lambda=0]\n"
                     "parameters: {demons.drive.answer.lambda: [0, 0.5]}\n"
                     "seeds: [1]\n"),
            file() + ":4:13: error: duplicate variant name 'lambda=0'\n"
                    "  note: first declared at " + file() + ":3:3\n"
                    "1 error\n");
}

TEST_F(SweepFile, EmptySeedList) {
  EXPECT_EQ(problems("variants: {base: []}\n"
                     "seeds: []\n"),
            file() + ":3:8: error: seeds: the seed list is empty\n"
                    "1 error\n");
  EXPECT_EQ(problems("variants: {base: []}\n"
                     "seeds: [1, -2, x]\n"),
            file() + ":3:12: error: seeds[1]: expected an integer seed >= 0, got an integer (-2)\n" +
                file() + ":3:16: error: seeds[2]: expected an integer seed >= 0, got a string ('x')\n"
                    "2 errors\n");
}

TEST_F(SweepFile, OtherMistakesAreLocatedToo) {
  EXPECT_EQ(problems("variant: {base: []}\n"
                     "seeds: [1]\n"
                     "metrics: {mean_episode_steps: smaller}\n"
                     "baseline: nobody\n"),
            file() + ":2:1: error: variant: unknown key\n"
                    "  note: did you mean 'variants'?\n" +
                file() + ":4:31: error: metrics.mean_episode_steps: expected lower or higher (which way is better), got 'smaller'\n" +
                file() + ":5:11: error: baseline: no variant is named 'nobody'\n"
                    "3 errors\n");
}

TEST_F(SweepFile, VariantsOnConfigsOfTheirOwn) {
  // No base: each variant names its config (relative to the sweep file), with or without overrides.
  fs::copy_file(testing::config("random_walk.yaml"), dir_ / "walk.yaml");
  std::ofstream(file()) << "overrides: [run.seed=3]\n"
                           "variants:\n"
                           "  car: {config: " << testing::config("mountain_car.yaml") << ", overrides: [run.episodes=2]}\n"
                           "  walk: {config: walk.yaml}\n"
                           "seeds: [1, 2]\n";
  Diagnostics d;
  const auto plan = load_sweep_file(file(), d);
  ASSERT_TRUE(plan) << d.report();
  EXPECT_EQ(plan->base, "");
  ASSERT_EQ(plan->variants.size(), 2u);
  EXPECT_EQ(plan->variants[0].config, testing::config("mountain_car.yaml"));
  EXPECT_EQ(plan->variants[1].config, (dir_ / "walk.yaml").string());
  EXPECT_TRUE(plan->variants[1].overrides.empty());
  const std::vector<SweepCell> cells = plan_cells(*plan);
  ASSERT_EQ(cells.size(), 4u);
  EXPECT_EQ(cells[1].config, testing::config("mountain_car.yaml"));
  EXPECT_EQ(cells[1].overrides, (std::vector<std::string>{"run.seed=3", "run.episodes=2", "run.seed=2"}));
  EXPECT_EQ(cells[2].config, (dir_ / "walk.yaml").string());
  validate_plan(*plan, d);
  EXPECT_FALSE(d.has_errors()) << d.report();
  EXPECT_TRUE(is_sweep_file(file()));

  // A variant with a config of its own is checked against that config, and located.
  std::ofstream(file()) << "variants:\n"
                           "  walk: {config: walk.yaml, overrides: [demons.drive.answer.lambda=0.5]}\n"
                           "seeds: [1]\n";
  Diagnostics bad;
  const auto walk = load_sweep_file(file(), bad);
  ASSERT_TRUE(walk) << bad.report();
  validate_plan(*walk, bad);
  EXPECT_EQ(bad.report().rfind(file() + ":2:41: error: demons.drive: no element named 'drive' in demons\n", 0), 0u) << bad.report();  // the walk has no `drive`
}

TEST_F(SweepFile, VariantConfigMistakes) {
  std::ofstream(file()) << "variants:\n"
                           "  a: {overrides: [run.steps=2]}\n"
                           "  b: {config: x.yaml, override: []}\n"
                           "seeds: [1]\n";
  Diagnostics d;
  EXPECT_FALSE(load_sweep_file(file(), d));
  EXPECT_EQ(d.report(), file() + ":2:6: error: variants.a.config: missing: the variant's config path, relative to this file\n" +
                            file() + ":3:23: error: variants.b.override: unknown key (a variant is a list of overrides or "
                                     "{config:, overrides:})\n"
                                     "  note: did you mean 'overrides'?\n"
                                     "2 errors\n");
  // Without base:, a variant that names no config has nothing to run.
  EXPECT_EQ(problems("variants: {a: [run.steps=2]}\nseeds: [1]\n").find("error"), std::string::npos);  // base: given by write()
  std::ofstream(file()) << "variants: {a: [run.steps=2]}\nseeds: [1]\n";
  Diagnostics none;
  EXPECT_FALSE(load_sweep_file(file(), none));
  EXPECT_EQ(none.report(), file() + ":1:1: error: base: missing: the base config's path, relative to this file (only a "
                                    "sweep whose every variant names its own config: can do without)\n"
                                    "1 error\n");
}

TEST(ShippedExperiments, ThePaperGridLoadsAndValidates) {
  Diagnostics d;
  const auto plan = load_sweep_file(std::string(HORDE_SOURCE_DIR) + "/configs/experiments/paper_grid.yaml", d);
  ASSERT_TRUE(plan) << d.report();
  validate_plan(*plan, d);
  EXPECT_FALSE(d.has_errors()) << d.report();
  // {Greedy-GQ x 2 opponents, Off-PAC round robin} and 3 baselines x 2 opponents, at 3 sizes; 5 seeds.
  EXPECT_EQ(plan->variants.size(), 27u);
  EXPECT_EQ(plan->seeds, (std::vector<std::uint64_t>{1, 2, 3, 4, 5}));
  EXPECT_EQ(plan_cells(*plan).size(), 135u);
  // The lever configs beside it compile as they are.
  std::size_t configs = 0;
  for (const auto& e : fs::directory_iterator(std::string(HORDE_SOURCE_DIR) + "/configs/experiments")) {
    if (is_sweep_file(e.path().string())) continue;
    const LoadedHorde loaded = load_horde(e.path().string(), {}, true);
    EXPECT_TRUE(loaded.ok()) << e.path() << "\n" << loaded.config.diagnostics.report();
    ++configs;
  }
  EXPECT_GE(configs, 1u);
}

TEST(ShippedAblations, EveryOneLoadsAndValidates) {
  std::size_t count = 0;
  for (const auto& e : fs::directory_iterator(std::string(HORDE_SOURCE_DIR) + "/configs/ablations")) {
    Diagnostics d;
    const auto plan = load_sweep_file(e.path().string(), d);
    ASSERT_TRUE(plan) << e.path() << "\n" << d.report();
    validate_plan(*plan, d);
    EXPECT_FALSE(d.has_errors()) << e.path() << "\n" << d.report();
    EXPECT_GE(plan->seeds.size(), 5u) << e.path();
    ++count;
  }
  EXPECT_GE(count, 2u);
}

TEST_F(SweepFile, BadSweepExitsTwoBeforeAnythingRuns) {
  write("variants:\n"
        "  slow: [demons.drive.answer.lamda=0.5]\n"
        "seeds: [1]\n");
  const testing::Result r = testing::run_horde("sweep " + file() + " --out " + (dir_ / "out").string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(file() + ":3:10: error: demons.drive.answer.lamda: no such key to set"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

}  // namespace
}  // namespace horde
