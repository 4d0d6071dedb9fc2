// Striker selection: the cost, uniqueness when the world models agree, hysteresis, ties.
#include <gtest/gtest.h>

#include "soccer/game.h"
#include "soccer/striker.h"
#include "soccer/team.h"

namespace horde::soccer {
namespace {

TEST(StrikerCost, SecondsToWalkTurnAndGoRound) {
  const SimParams p;
  const StrikerCost cost(p.striker, p.player);
  WorldModel wm;
  wm.self_pos = {-3.2, 0};
  wm.self_heading = 0;
  wm.ball.pos = {0, 0};
  EXPECT_NEAR(cost.cost(wm, false, 0, 100), 3.0 / 0.7, 1e-12);  // (3.2 - 0.2) m at 0.7 m/s, facing it
  wm.self_heading = kPi / 2;
  EXPECT_NEAR(cost.cost(wm, false, 0, 100), 3.0 / 0.7 + (kPi / 2) * 0.67, 1e-12);
  EXPECT_NEAR(cost.cost(wm, true, 0, 100), 3.0 / 0.7 + (kPi / 2) * 0.67 + 3.0, 1e-12);
  // On the wrong side of the ball (between it and the opponent goal): a detour.
  wm.self_pos = {3.2, 0};
  wm.self_heading = kPi;
  EXPECT_NEAR(cost.cost(wm, false, 0, 100), 3.0 / 0.7 + 1.5, 1e-12);
  // An opponent close to the ball on my side of it.
  wm.self_pos = {-3.2, 0};
  wm.self_heading = 0;
  wm.opponents[0].pos = {-0.5, 0.2};
  wm.opponents[0].seen_cycle = 0;
  EXPECT_NEAR(cost.cost(wm, false, 10, 100), 3.0 / 0.7 + 0.3, 1e-12);
  EXPECT_NEAR(cost.cost(wm, false, 1000, 100), 3.0 / 0.7, 1e-12);  // seen too long ago
}

TEST(SelectStriker, LowestCostTiesToLowerNumberHysteresisForTheCurrent) {
  const double costs[] = {0, 4.0, 3.0, 3.0, 3.5};
  const bool all[] = {false, true, true, true, true};
  EXPECT_EQ(select_striker(costs, all, 5, -1, 1.0), 2);  // tie 2 vs 3 -> 2
  EXPECT_EQ(select_striker(costs, all, 5, 4, 1.0), 4);   // 3.5 - 1 beats 3.0
  EXPECT_EQ(select_striker(costs, all, 5, 1, 1.0), 1);   // 4 - 1 = 3 ties 3 -> lower number 1
  EXPECT_EQ(select_striker(costs, all, 5, 1, 0.9), 2);
  const bool none[] = {false, false, false, false, false};
  EXPECT_EQ(select_striker(costs, none, 5, -1, 1.0), -1);
}

TEST(SelectStriker, AgentsThatAgreeOnTheCostsPickExactlyOneStriker) {
  // Every agent evaluates the same table (its own fresh cost equals what it broadcast).
  const double costs[] = {0, 2.5, 1.25, 7.0, 1.3, 2.0, 9.0};
  const bool available[] = {false, true, true, true, true, true, true};
  for (int current = -1; current < 7; ++current) {
    int chosen = -2;
    for (int agent = 1; agent < 7; ++agent) {
      const int s = select_striker(costs, available, 7, current, 1.0);
      if (chosen == -2) chosen = s;
      EXPECT_EQ(s, chosen) << "agent " << agent;
    }
  }
}

TEST(StrikerInGame, WithFullStateAlmostAlwaysExactlyOneStriker) {
  SimParams p;
  p.perception.mode = PerceptionMode::kFullState;
  p.clock.game_cycles = 6000;
  GameOptions options;
  options.team_size = 5;
  Game game(p, team_preset("hand_tuned"), team_preset("marker"), options);
  game.play();
  const auto& c = game.stats().striker_cycles;
  const double total = c[0] + c[1] + c[2];
  ASSERT_GT(total, 1000);
  // Costs travel by messages (each agent speaks every 10 cycles), so short disagreements remain.
  EXPECT_GT(c[1] / total, 0.9) << c[0] << " " << c[1] << " " << c[2];
}

}  // namespace
}  // namespace horde::soccer
