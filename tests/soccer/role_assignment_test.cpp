// Role assignment strategies: SCRAM against brute force, the hand-tuned priorities, static roles.
#include <gtest/gtest.h>

#include "core/rng.h"
#include "soccer/role_strategy.h"
#include "soccer/scram.h"

namespace horde::soccer {
namespace {

TEST(Scram, MatchesBruteForceUpToEightAgents) {
  Rng rng(2024);
  ScramSolver solver;
  for (int n = 1; n <= 8; ++n) {
    for (int trial = 0; trial < (n <= 6 ? 40 : 6); ++trial) {
      const int k = n + static_cast<int>(rng.below(n <= 7 ? 2 : 1));  // sometimes a spare position
      Vec2 agents[8], positions[9];
      for (int i = 0; i < n; ++i) agents[i] = {rng.uniform(-15, 15), rng.uniform(-10, 10)};
      for (int j = 0; j < k; ++j) positions[j] = {rng.uniform(-15, 15), rng.uniform(-10, 10)};
      int dp[8], brute[8];
      const ScramCost a = solver.solve(agents, n, positions, k, dp);
      const ScramCost b = scram_brute_force(agents, n, positions, k, brute);
      ASSERT_DOUBLE_EQ(a.max_squared, b.max_squared) << "n = " << n << " trial " << trial;
      ASSERT_NEAR(a.sum_squared, b.sum_squared, 1e-9 * b.sum_squared) << "n = " << n << " trial " << trial;
      // The returned mapping is injective and has the reported cost.
      ScramCost check;
      bool used[9] = {};
      for (int i = 0; i < n; ++i) {
        ASSERT_FALSE(used[dp[i]]);
        used[dp[i]] = true;
        const double d = norm2(agents[i] - positions[dp[i]]);
        check.max_squared = std::max(check.max_squared, d);
        check.sum_squared += d;
      }
      EXPECT_DOUBLE_EQ(check.max_squared, a.max_squared);
      EXPECT_NEAR(check.sum_squared, a.sum_squared, 1e-9 * a.sum_squared);
    }
  }
}

TEST(Scram, PrefersTheSmallerMaximumOverTheSmallerSum) {
  // Agents at 0 and 10 on a line, positions at 9 and 11: crossing costs max 9 (sum 82),
  // keeping order costs max 11 (sum 81+1 = 82 + ...); SCRAM must minimise the maximum.
  const Vec2 agents[] = {{0, 0}, {10, 0}};
  const Vec2 positions[] = {{9, 0}, {11, 0}};
  int map[2];
  ScramSolver solver;
  const ScramCost c = solver.solve(agents, 2, positions, 2, map);
  EXPECT_EQ(map[0], 0);  // 0 -> 9 (distance 9) and 10 -> 11 (1): max 9
  EXPECT_EQ(map[1], 1);
  EXPECT_DOUBLE_EQ(c.max_squared, 81);
  EXPECT_DOUBLE_EQ(c.sum_squared, 82);
  // Two positions equally far for the longest walk: the sum of squares decides.
  const Vec2 a2[] = {{0, 0}, {0, 1}};
  const Vec2 p2[] = {{5, 0}, {5, 1}};
  solver.solve(a2, 2, p2, 2, map);
  EXPECT_EQ(map[0], 0);
  EXPECT_EQ(map[1], 1);
}

RoleContext context(int self, int striker, const RoleTargets& targets) {
  RoleContext ctx;
  ctx.self = self;
  ctx.team_size = 5;
  ctx.striker = striker;
  ctx.has_goalie = true;
  ctx.targets = &targets;
  ctx.positions = {Vec2{-14, 0}, Vec2{-1, 0}, Vec2{-7, 0}, Vec2{-2, 4}, Vec2{-2, -4}};
  return ctx;
}

RoleTargets sample_targets() {
  RoleTargets t{};
  t[static_cast<int>(Role::kST)] = {-2, 0};
  t[static_cast<int>(Role::kBM)] = {-8, 0};
  t[static_cast<int>(Role::kFL)] = {0, 2};
  t[static_cast<int>(Role::kFR)] = {0, -2};
  return t;
}

TEST(HandTuned, RolesInPriorityOrderToTheNearestFreeAgent) {
  const RoleTargets t = sample_targets();
  HandTunedRoles s;
  // Striker is slot 1; supporters 2, 3, 4 fill ST, BM, FL in that order.
  // ST (-2, 0): nearest of (-7,0), (-2,4), (-2,-4) is a tie at 4 between 3 and 4 -> slot 3 (lower).
  EXPECT_EQ(s.choose(context(3, 1, t)), Role::kST);
  EXPECT_EQ(s.choose(context(2, 1, t)), Role::kBM);  // BM (-8, 0): slot 2
  EXPECT_EQ(s.choose(context(4, 1, t)), Role::kFL);  // FL left for slot 4
  // Striker is slot 2: supporters 1, 3, 4 -> ST slot 1, BM: slot 3 (dist^2 52) vs 4 (52) tie -> 3.
  EXPECT_EQ(s.choose(context(1, 2, t)), Role::kST);
  EXPECT_EQ(s.choose(context(3, 2, t)), Role::kBM);
  EXPECT_EQ(s.choose(context(4, 2, t)), Role::kFL);
}

TEST(Static, RoleFollowsTheUniformNumberOnly) {
  const RoleTargets t = sample_targets();
  StaticRoles s;
  EXPECT_EQ(s.choose(context(1, 2, t)), kRolePriority[0]);
  EXPECT_EQ(s.choose(context(2, 1, t)), kRolePriority[1]);
  EXPECT_EQ(s.choose(context(4, 1, t)), kRolePriority[3]);
}

TEST(ScramRoles, SupportersGetThePriorityTargetsWithTheSmallestLongestWalk) {
  const RoleTargets t = sample_targets();
  ScramRoles s;
  // Supporters 2 (-7,0), 3 (-2,4), 4 (-2,-4) onto ST (-2,0), BM (-8,0), FL (0,2).
  // Best: 2->BM (1), 3->FL (2^2+2^2=8), 4->ST (16): max 16. Any other mapping has a longer walk.
  EXPECT_EQ(s.choose(context(2, 1, t)), Role::kBM);
  EXPECT_EQ(s.choose(context(3, 1, t)), Role::kFL);
  EXPECT_EQ(s.choose(context(4, 1, t)), Role::kST);
}

TEST(ExternalRoles, ReturnsWhatWasSetAndRejectsTheStrikerRole) {
  const RoleTargets t = sample_targets();
  ExternalRoles s;
  EXPECT_EQ(s.choose(context(3, 1, t)), Role::kST);  // fallback: hand-tuned
  s.set_role(3, Role::kEX1R);
  EXPECT_EQ(s.choose(context(3, 1, t)), Role::kEX1R);
  EXPECT_THROW(s.set_role(3, Role::kSK), std::invalid_argument);
  EXPECT_THROW(make_role_strategy("psychic"), std::invalid_argument);
  EXPECT_EQ(make_role_strategy("scram")->name(), "scram");
}

}  // namespace
}  // namespace horde::soccer
