// Rule constants: the simulator's defaults are those of SOCCER.md. (configs/soccer/sim.yaml
// and the soccer_roles keys that read them are tested in tests/apps/soccer_config_test.cpp.)
#include <gtest/gtest.h>

#include "soccer/field.h"
#include "soccer/params.h"

namespace horde::soccer {
namespace {

TEST(RuleConstants, DefaultsAreThoseOfSoccerMd) {
  const SimParams p;
  EXPECT_DOUBLE_EQ(p.clock.cycle_seconds, 0.02);
  EXPECT_EQ(p.clock.vision_period_cycles, 3);
  EXPECT_EQ(p.clock.role_decision_cycles, 100);
  EXPECT_EQ(p.clock.game_cycles, 30000);
  EXPECT_DOUBLE_EQ(p.field.length, 30);
  EXPECT_DOUBLE_EQ(p.field.width, 20);
  EXPECT_DOUBLE_EQ(p.field.goal_width, 2.1);
  EXPECT_DOUBLE_EQ(p.field.penalty_depth, 1.8);
  EXPECT_DOUBLE_EQ(p.field.penalty_width, 6.0);
  EXPECT_DOUBLE_EQ(p.field.centre_circle_radius, 2.0);
  EXPECT_DOUBLE_EQ(p.ball.radius, 0.042);
  EXPECT_DOUBLE_EQ(p.ball.roll_tau, 0.95);
  EXPECT_DOUBLE_EQ(p.ball.stop_speed, 0.02);
  EXPECT_DOUBLE_EQ(p.player.forward_speed, 0.70);
  EXPECT_DOUBLE_EQ(p.skills.kick_reach, 0.44);
  EXPECT_DOUBLE_EQ(p.skills.kick_max_distance, 8);
  EXPECT_DOUBLE_EQ(p.perception.view_cone_deg, 120);
  EXPECT_EQ(p.communication.max_message_chars, 20);
  EXPECT_DOUBLE_EQ(p.referee.goal_pause_seconds, 3);
  EXPECT_DOUBLE_EQ(p.referee.drop_ball_seconds, 15);
  EXPECT_DOUBLE_EQ(p.referee.crowding_opponent_radius, 0.8);
  EXPECT_DOUBLE_EQ(p.referee.crowding_second_radius, 0.4);
  EXPECT_DOUBLE_EQ(p.referee.crowding_third_radius, 1.0);
  EXPECT_DOUBLE_EQ(p.reward.cycle_penalty, 0.01);
  EXPECT_DOUBLE_EQ(p.reward.crowd_radius, 1.5);
  EXPECT_DOUBLE_EQ(p.reward.crowd_penalty, 5);
  EXPECT_DOUBLE_EQ(p.reward.goal_reward, 100);
  const Field f(p.field);
  EXPECT_DOUBLE_EQ(f.half_length, 15);
  EXPECT_DOUBLE_EQ(f.half_goal_width, 1.05);
  EXPECT_TRUE(f.in_own_penalty_area({-13.3, 2.9}));
  EXPECT_FALSE(f.in_own_penalty_area({-13.1, 0}));
  EXPECT_TRUE(f.inside({15.04, 0}, 0.042));   // on the line: still in play
  EXPECT_FALSE(f.inside({15.05, 0}, 0.042));  // the whole ball is over
}

}  // namespace
}  // namespace horde::soccer
