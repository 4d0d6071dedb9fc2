// Multirun values and their expansion (apps/horde/multirun.h): comma lists, range(), choice(),
// grid and zip, with the exact cell lists; and the plan of a -m command line.
#include "apps/horde/multirun.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "apps/horde/sweep_plan.h"

namespace horde {
namespace {

using Values = std::vector<std::string>;
using Cells = std::vector<std::vector<std::string>>;

Values values(const std::string& text) {
  std::string error;
  auto v = sweep_values(text, &error);
  EXPECT_EQ(error, "") << text;
  return v ? *v : Values{"<single>"};
}

std::string error_of(const std::string& text) {
  std::string error;
  sweep_values(text, &error);
  return error;
}

TEST(SweepValues, CommaListsSplitOnlyAtTheTopLevel) {
  EXPECT_EQ(values("0,0.4,0.8"), (Values{"0", "0.4", "0.8"}));
  EXPECT_EQ(values("a, b ,c"), (Values{"a", "b", "c"}));
  EXPECT_EQ(values("[1, 2],[3]"), (Values{"[1, 2]", "[3]"}));
  EXPECT_EQ(values("{a: 1, b: 2},x"), (Values{"{a: 1, b: 2}", "x"}));
  EXPECT_EQ(values("'a,b',c"), (Values{"'a,b'", "c"}));
  EXPECT_EQ(values("0.4"), Values{"<single>"});
  EXPECT_EQ(values("[1, 2]"), Values{"<single>"});
}

TEST(SweepValues, RangesExcludeTheirStop) {
  EXPECT_EQ(values("range(1,6)"), (Values{"1", "2", "3", "4", "5"}));
  EXPECT_EQ(values("range(0, 10, 3)"), (Values{"0", "3", "6", "9"}));
  EXPECT_EQ(values("range(5,1,-2)"), (Values{"5", "3"}));
  EXPECT_EQ(values("range(0,1,0.25)"), (Values{"0", "0.25", "0.5", "0.75"}));
  EXPECT_EQ(values("choice(greedy_gq, off_pac)"), (Values{"greedy_gq", "off_pac"}));
}

TEST(SweepValues, BadRangesSayWhy) {
  EXPECT_EQ(error_of("range(1)"), "'range(1)': expected range(start, stop[, step])");
  EXPECT_EQ(error_of("range(1,x)"), "'range(1,x)': 'x' is not a number");
  EXPECT_EQ(error_of("range(1,5,0)"), "'range(1,5,0)': the step is 0");
  EXPECT_EQ(error_of("range(5,1)"), "'range(5,1)': the range is empty");
  EXPECT_EQ(error_of("choice()"), "'choice()': expected choice(a, b, ...)");
}

TEST(ExpandAxes, GridVariesTheLastKeyFastest) {
  const std::vector<SweepAxis> axes = {{"a", {"1", "2"}}, {"b", {"x", "y", "z"}}};
  EXPECT_EQ(expand_axes(axes, Expansion::grid),
            (Cells{{"a=1", "b=x"}, {"a=1", "b=y"}, {"a=1", "b=z"}, {"a=2", "b=x"}, {"a=2", "b=y"}, {"a=2", "b=z"}}));
  EXPECT_EQ(expand_axes({}, Expansion::grid), Cells{{}});
}

TEST(ExpandAxes, ZipPairsTheKthValues) {
  const std::vector<SweepAxis> axes = {{"a", {"1", "2"}}, {"+b", {"x", "y"}}};
  EXPECT_EQ(expand_axes(axes, Expansion::zip), (Cells{{"a=1", "+b=x"}, {"a=2", "+b=y"}}));
  EXPECT_THROW(expand_axes({{"a", {"1", "2"}}, {"b", {"x"}}}, Expansion::zip), std::invalid_argument);
}

TEST(CombinationName, ShortensKeysToTheirLastSegmentWhenUnique) {
  const std::vector<SweepAxis> axes = {{"demons.drive.answer.lambda", {"0"}}, {"demons.drive.learner.alpha", {"0.1"}}};
  EXPECT_EQ(combination_name(axes, {"demons.drive.answer.lambda=0", "demons.drive.learner.alpha=0.1"}), "lambda=0,alpha=0.1");
  const std::vector<SweepAxis> same = {{"demons.a.answer.lambda", {"0"}}, {"demons.b.answer.lambda", {"1"}}};
  EXPECT_EQ(combination_name(same, {"demons.a.answer.lambda=0", "demons.b.answer.lambda=1"}),
            "demons.a.answer.lambda=0,demons.b.answer.lambda=1");
}

TEST(PlanFromCommandLine, SeedsVariantsAndCommonOverrides) {
  Diagnostics d;
  const std::string base = std::string(HORDE_SOURCE_DIR) + "/configs/examples/mountain_car.yaml";
  auto plan = plan_from_command_line(base, {"demons.drive.answer.lambda=0,0.5", "run.seed=range(1,3)", "run.episodes=2"}, d);
  ASSERT_TRUE(plan) << d.report();
  EXPECT_EQ(plan->seeds, (std::vector<std::uint64_t>{1, 2}));
  ASSERT_EQ(plan->common.size(), 1u);
  EXPECT_EQ(plan->common[0].text, "run.episodes=2");
  ASSERT_EQ(plan->variants.size(), 2u);
  EXPECT_EQ(plan->variants[0].name, "lambda=0");
  EXPECT_EQ(plan->variants[1].name, "lambda=0.5");
  EXPECT_EQ(plan->baseline, "lambda=0");
  const std::vector<SweepCell> cells = plan_cells(*plan);
  ASSERT_EQ(cells.size(), 4u);
  EXPECT_EQ(cells[3].overrides,
            (std::vector<std::string>{"run.episodes=2", "demons.drive.answer.lambda=0.5", "run.seed=2"}));
  EXPECT_EQ(cells[3].folder, "cells/lambda=0.5/seed2");
  validate_plan(*plan, d);
  EXPECT_FALSE(d.has_errors()) << d.report();
}

TEST(PlanFromCommandLine, WithoutSweptSeedsUsesTheConfigsSeedAndOneVariant) {
  Diagnostics d;
  auto plan = plan_from_command_line(std::string(HORDE_SOURCE_DIR) + "/configs/examples/random_walk.yaml", {"run.steps=10"}, d);
  ASSERT_TRUE(plan) << d.report();
  EXPECT_EQ(plan->seeds, std::vector<std::uint64_t>{1});
  ASSERT_EQ(plan->variants.size(), 1u);
  EXPECT_EQ(plan->variants[0].name, "base");
}

TEST(PlanFromCommandLine, BadValuesAreReportedAtTheirOverride) {
  Diagnostics d;
  EXPECT_FALSE(plan_from_command_line("x.yaml", {"run.seed=range(3,1)", "run.seed=1,two"}, d));
  EXPECT_EQ(d.report(),
            "override #1 `run.seed=range(3,1)`: error: 'range(3,1)': the range is empty\n"
            "override #2 `run.seed=1,two`: error: run.seed: expected an integer seed >= 0, got 'two'\n"
            "2 errors\n");
}

}  // namespace
}  // namespace horde
