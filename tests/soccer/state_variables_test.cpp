// The paper's state variables: values for a hand-built world model, angle range, counts.
#include <gtest/gtest.h>

#include <cmath>

#include "soccer/game.h"
#include "soccer/state_variables.h"
#include "soccer/team.h"

namespace horde::soccer {
namespace {

TEST(StateVariables, CountsAndNamesForTheShippedConfigs) {
  EXPECT_EQ(state_variable_count({1, 3, 3}), 18);
  EXPECT_EQ(state_variable_count({1, 5, 5}), 28);
  EXPECT_EQ(state_variable_count({1, 7, 7}), 38);   // = 608 active tiles / 16 tilings in the paper
  EXPECT_EQ(state_variable_count({3, 7, 6}), 30);   // the paper's stated 30 for 7v7
  EXPECT_EQ(state_variable_count({2, 3, 3}), 15);   // the paper's literal n_start = 2 for 3v3
  const auto names = state_variable_names({2, 3, 1});
  const std::vector<std::string> want = {"hb", "bo", "hbo", "a2b", "y2a2b", "a2bx", "a3b", "y3a3b", "a3bx", "c1b", "c1bx"};
  EXPECT_EQ(names, want);
  EXPECT_THROW(validate_state_variables({1, 4, 3}, 3), std::invalid_argument);
  EXPECT_THROW(validate_state_variables({3, 2, 1}, 3), std::invalid_argument);
  EXPECT_NO_THROW(validate_state_variables({1, 3, 3}, 3));
}

TEST(StateVariables, ValuesOfAHandBuiltWorldModel) {
  GameOptions o;
  o.team_size = 3;
  Game game(SimParams{}, team_preset("hand_tuned"), team_preset("marker"), o);
  const int g = player_index(Side::kLeft, 1);
  WorldModel& wm = game.mutable_world_model(g);
  wm.ball.pos = {0, 5};
  wm.self_pos = {-5, 0};
  wm.self_heading = kPi / 2;
  wm.mates[0].pos = {-14, 0};
  wm.mates[0].heading = 0;
  wm.mates[2].pos = {3, 5};
  wm.mates[2].heading = kPi;
  for (auto& opp : wm.opponents) opp.seen_cycle = kNever;
  wm.opponents[1].pos = {1, 5};
  wm.opponents[1].seen_cycle = 0;
  wm.opponents[2].pos = {0, 8};
  wm.opponents[2].seen_cycle = 0;
  double v[kMaxStateVariables];
  ASSERT_EQ(extract_state_variables(game, g, {1, 3, 3}, v), 18);
  const double expected[18] = {
      std::sqrt(250.0), std::sqrt(250.0), (kPi - std::atan(0.75)) / 2,   // |hb|, |bo|, angle hbo
      std::sqrt(221.0), std::atan2(5.0, 14.0) / 2, (kPi - std::atan(5.0 / 14)) / 2,  // goalie a1
      std::sqrt(50.0), -kPi / 8, 3 * kPi / 8,                            // the agent itself, a2
      3.0, 0.0, 0.0,                                                     // a3 faces the ball, on its x line
      1.0, 0.0,                                                          // nearest opponent
      3.0, -kPi / 4,                                                     // next: straight above the ball
      std::hypot(30.0, 20.0), 0.0};                                      // a third is unknown: far away
  for (int i = 0; i < 18; ++i) EXPECT_NEAR(v[i], expected[i], 1e-12) << state_variable_names({1, 3, 3})[i];
}

TEST(StateVariables, AnglesStayWithinPlusMinusHalfPiDuringPlay) {
  SimParams p;
  p.clock.game_cycles = 3000;
  GameOptions o;
  o.team_size = 7;
  Game game(p, team_preset("hand_tuned"), team_preset("swarm"), o);
  const StateVariableConfig c{1, 7, 7};
  const auto names = state_variable_names(c);
  double v[kMaxStateVariables];
  int checked = 0;
  while (!game.over()) {
    game.step();
    if (game.state().cycle % 100 != 0) continue;
    for (int k = 0; k < 7; ++k) {
      ASSERT_EQ(extract_state_variables(game, player_index(Side::kLeft, k), c, v), 38);
      for (int i = 0; i < 38; ++i) {
        const bool angle = names[i].find('x') != std::string::npos || names[i][0] == 'y' || names[i] == "hbo";
        if (angle) {
          ASSERT_LE(std::fabs(v[i]), kPi / 2 + 1e-12) << names[i];
        } else {
          ASSERT_GE(v[i], 0) << names[i];
          ASSERT_LE(v[i], 40) << names[i];
        }
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 30 * 7 * 38);
}

}  // namespace
}  // namespace horde::soccer
