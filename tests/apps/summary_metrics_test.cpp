// Metrics by dotted path into summary.json (apps/horde/summary_metrics.h): object keys, demons
// by name, series bins by index, negative index and `last`; and the defaults per run kind.
#include "apps/horde/summary_metrics.h"

#include <gtest/gtest.h>

namespace horde {
namespace {

using nlohmann::json;

const json kRun = json::parse(R"({"status": "done", "mean_episode_steps_last_tenth": 180.5,
  "demons": [{"name": "drive", "mean_abs_td_error": 1.5}, {"name": "steps_to_go", "mean_abs_td_error": 0.25}]})");
const json kSeries = json::parse(R"({"series": {"mean_goal_difference": 0.75,
  "bins": [{"first_game": 0, "mean_goal_difference": -1}, {"first_game": 20, "mean_goal_difference": 2}]}})");

TEST(SummaryValue, FollowsKeysNamesAndIndices) {
  EXPECT_EQ(summary_value(kRun, "mean_episode_steps_last_tenth"), 180.5);
  EXPECT_EQ(summary_value(kRun, "demons.steps_to_go.mean_abs_td_error"), 0.25);
  EXPECT_EQ(summary_value(kRun, "demons.0.mean_abs_td_error"), 1.5);
  EXPECT_EQ(summary_value(kSeries, "series.mean_goal_difference"), 0.75);
  EXPECT_EQ(summary_value(kSeries, "series.bins.last.mean_goal_difference"), 2);
  EXPECT_EQ(summary_value(kSeries, "series.bins.-2.mean_goal_difference"), -1);
  EXPECT_FALSE(summary_value(kRun, "status"));                      // not a number
  EXPECT_FALSE(summary_value(kRun, "demons.nobody.mean_abs_td_error"));
  EXPECT_FALSE(summary_value(kSeries, "series.bins.2.mean_goal_difference"));
  EXPECT_FALSE(summary_value(nullptr, "anything"));
}

// A demon's name may hold dots (a timescale: goal@0.9): the longest name that ends where a
// segment ends is taken, so neither "goal" nor "goal@0" shadows it.
TEST(SummaryValue, NamesWithDotsAreFound) {
  const json run = json::parse(R"({"demons": [{"name": "goal", "rupee": 1}, {"name": "goal@0.9", "rupee": 2},
    {"name": "goal@0.9.x", "rupee": 3}, {"name": "goal@0", "rupee": 4}]})");
  EXPECT_EQ(summary_value(run, "demons.goal.rupee"), 1);
  EXPECT_EQ(summary_value(run, "demons.goal@0.9.rupee"), 2);
  EXPECT_EQ(summary_value(run, "demons.goal@0.9.x.rupee"), 3);
  EXPECT_EQ(summary_value(run, "demons.goal@0.rupee"), 4);
  EXPECT_FALSE(summary_value(run, "demons.goal@0.9"));  // an object, not a number
}

TEST(DefaultMetrics, DependOnTheRunKind) {
  const auto run = default_metrics(kRun);
  ASSERT_EQ(run.size(), 3u);
  EXPECT_EQ(run[0].path, "mean_episode_steps_last_tenth");
  EXPECT_FALSE(run[0].higher_is_better);
  EXPECT_EQ(run[2].path, "demons.steps_to_go.mean_abs_td_error");
  const auto series = default_metrics(kSeries);
  ASSERT_EQ(series.size(), 2u);
  EXPECT_EQ(series[1].path, "series.bins.last.mean_goal_difference");
  EXPECT_TRUE(series[1].higher_is_better);
}

}  // namespace
}  // namespace horde
