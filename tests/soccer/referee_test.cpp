// Referee cases: kick-off, goal and pause, goal kick, corner, kick-in, set-piece distance,
// drop ball, crowding, and no goal straight from the kick-off taker.
#include <gtest/gtest.h>

#include "soccer/referee.h"

namespace horde::soccer {
namespace {

class RefereeTest : public ::testing::Test {
 protected:
  RefereeTest() : field(p.field), referee(p, field) {
    state.team_size = 5;
    referee.kick_off(state, ref, Side::kLeft);
  }
  void play_on_with_ball(Vec2 pos, int last_touch) {
    ref.mode = PlayMode::kPlayOn;
    ref.mode_cycle = state.cycle;
    ref.last_touch = last_touch;
    ref.kickoff_taker = -1;
    state.ball.pos = pos;
  }
  SimParams p;
  Field field;
  Referee referee;
  GameState state;
  RefereeState ref;
};

TEST_F(RefereeTest, KickOffPutsEveryoneInTheOwnHalfAndDefendersOutsideTheCircle) {
  EXPECT_EQ(ref.mode, PlayMode::kKickOff);
  EXPECT_EQ(ref.taker, Side::kLeft);
  EXPECT_EQ(state.ball.pos, Vec2(0, 0));
  for (int k = 0; k < 5; ++k) {
    EXPECT_LT(state.body(Side::kLeft, k).pos.x, 0);
    EXPECT_GT(state.body(Side::kRight, k).pos.x, 0);
    EXPECT_GE(norm(state.body(Side::kRight, k).pos), 2.0);
  }
  EXPECT_LT(norm(state.body(Side::kLeft, 1).pos), p.skills.kick_reach);  // the taker stands at the ball
  EXPECT_NEAR(state.body(Side::kLeft, 0).pos.x, -14, 1e-12);           // goalie on its line
  EXPECT_NEAR(state.body(Side::kRight, 0).pos.x, 14, 1e-12);
}

TEST_F(RefereeTest, DefendersAreKeptOutOfTheCircleDuringKickOff) {
  state.body(Side::kRight, 2).pos = {-0.5, 0.3};  // in the circle and in the wrong half
  referee.enforce(state, ref);
  const Vec2 moved = state.body(Side::kRight, 2).pos;
  EXPECT_GE(moved.x, p.player.radius - 1e-12);
  EXPECT_GE(norm(moved), p.field.centre_circle_radius + p.player.radius - 1e-9);
}

TEST_F(RefereeTest, GoalPausesThreeSecondsThenTheConcedingTeamKicksOff) {
  play_on_with_ball({15.05, 0.5}, player_index(Side::kLeft, 2));
  EXPECT_EQ(referee.judge(state, ref), RefereeEvent::kGoalLeft);
  EXPECT_EQ(ref.score[0], 1);
  EXPECT_EQ(ref.mode, PlayMode::kGoalPause);
  for (int c = 0; c < 149; ++c) {
    ++state.cycle;
    referee.judge(state, ref);
    ASSERT_EQ(ref.mode, PlayMode::kGoalPause) << c;
  }
  ++state.cycle;
  referee.judge(state, ref);
  EXPECT_EQ(ref.mode, PlayMode::kKickOff);
  EXPECT_EQ(ref.taker, Side::kRight);
  EXPECT_EQ(state.ball.pos, Vec2(0, 0));
  EXPECT_LT(norm(state.body(Side::kRight, 1).pos), p.skills.kick_reach);
}

TEST_F(RefereeTest, BallOverTheGoalLineGivesGoalKickOrCorner) {
  play_on_with_ball({15.05, 1.2}, player_index(Side::kLeft, 3));  // attacker touched last
  EXPECT_EQ(referee.judge(state, ref), RefereeEvent::kNone);
  EXPECT_EQ(ref.mode, PlayMode::kGoalKick);
  EXPECT_EQ(ref.taker, Side::kRight);
  EXPECT_EQ(state.ball.pos, Vec2(15 - 1.8, 0));

  play_on_with_ball({15.05, 3.0}, player_index(Side::kRight, 3));  // defender touched last
  referee.judge(state, ref);
  EXPECT_EQ(ref.mode, PlayMode::kCornerKick);
  EXPECT_EQ(ref.taker, Side::kLeft);
  EXPECT_NEAR(state.ball.pos.x, 15 - 0.042, 1e-12);
  EXPECT_NEAR(state.ball.pos.y, 10 - 0.042, 1e-12);

  play_on_with_ball({-15.05, -4.0}, player_index(Side::kRight, 1));  // right attacked, touched last
  referee.judge(state, ref);
  EXPECT_EQ(ref.mode, PlayMode::kGoalKick);
  EXPECT_EQ(ref.taker, Side::kLeft);
  EXPECT_EQ(state.ball.pos, Vec2(-15 + 1.8, 0));
  EXPECT_EQ(ref.score[0] + ref.score[1], 0);
}

TEST_F(RefereeTest, BallOverTheTouchlineGivesKickInToTheOtherTeam) {
  play_on_with_ball({3.0, -10.05}, player_index(Side::kRight, 4));
  referee.judge(state, ref);
  EXPECT_EQ(ref.mode, PlayMode::kKickIn);
  EXPECT_EQ(ref.taker, Side::kLeft);
  EXPECT_NEAR(state.ball.pos.x, 3.0, 1e-12);
  EXPECT_NEAR(state.ball.pos.y, -10 + 0.042, 1e-12);
  // The ball on the line is still in play.
  play_on_with_ball({3.0, 10.04}, player_index(Side::kRight, 4));
  referee.judge(state, ref);
  EXPECT_EQ(ref.mode, PlayMode::kPlayOn);
}

TEST_F(RefereeTest, OpponentsKeepTheFreeKickDistanceAndTheTakerRestartsPlay) {
  play_on_with_ball({3.0, -10.05}, player_index(Side::kRight, 4));
  referee.judge(state, ref);
  state.body(Side::kRight, 2).pos = state.ball.pos + Vec2{0.5, 0.3};
  referee.enforce(state, ref);
  EXPECT_NEAR(distance(state.body(Side::kRight, 2).pos, state.ball.pos), 2.0, 1e-9);
  referee.on_touch(ref, player_index(Side::kLeft, 2), state);
  EXPECT_EQ(ref.mode, PlayMode::kPlayOn);
  EXPECT_EQ(ref.last_touch, player_index(Side::kLeft, 2));
}

TEST_F(RefereeTest, UntouchedSetPieceBecomesDropBallAfterFifteenSeconds) {
  play_on_with_ball({3.0, -10.05}, player_index(Side::kRight, 4));
  referee.judge(state, ref);
  state.cycle += 749;
  referee.judge(state, ref);
  EXPECT_EQ(ref.mode, PlayMode::kKickIn);
  state.cycle += 1;
  referee.judge(state, ref);
  EXPECT_EQ(ref.mode, PlayMode::kPlayOn);
  EXPECT_EQ(ref.drop_balls, 1);
}

TEST_F(RefereeTest, CrowdingMovesTheSecondAndThirdClosestToTheTouchline) {
  play_on_with_ball({0, 0}, -1);
  for (int k = 0; k < 5; ++k) {
    state.body(Side::kLeft, k).pos = {-5.0 - k, 5.0};
    state.body(Side::kRight, k).pos = {5.0 + k, 5.0};
  }
  state.body(Side::kRight, 3).pos = {0.6, 0};       // an opponent within 0.8 m
  state.body(Side::kLeft, 1).pos = {-0.25, 0};      // closest: stays
  state.body(Side::kLeft, 2).pos = {0, -0.35};      // 2nd, within 0.4: moved
  state.body(Side::kLeft, 3).pos = {-0.9, -0.1};    // 3rd, within 1.0: moved
  state.body(Side::kLeft, 0).pos = {0.1, 0.1};      // the goalie does not count
  referee.enforce(state, ref);
  EXPECT_EQ(state.body(Side::kLeft, 1).pos, Vec2(-0.25, 0));
  EXPECT_EQ(state.body(Side::kLeft, 2).pos, Vec2(0, -10));
  EXPECT_EQ(state.body(Side::kLeft, 3).pos, Vec2(-0.9, -10));
  EXPECT_EQ(state.body(Side::kLeft, 0).pos, Vec2(0.1, 0.1));
  EXPECT_EQ(ref.crowding_removals, 2);

  // Without an opponent near the ball nothing happens.
  state.body(Side::kRight, 3).pos = {0.9, 0};
  state.body(Side::kLeft, 2).pos = {0, -0.35};
  referee.enforce(state, ref);
  EXPECT_EQ(state.body(Side::kLeft, 2).pos, Vec2(0, -0.35));
  // The 3rd-closest at 1.05 m stays.
  state.body(Side::kRight, 3).pos = {0.6, 0};
  state.body(Side::kLeft, 2).pos = {0, -0.5};
  state.body(Side::kLeft, 3).pos = {-1.05, 0};
  referee.enforce(state, ref);
  EXPECT_EQ(state.body(Side::kLeft, 2).pos, Vec2(0, -0.5));
  EXPECT_EQ(state.body(Side::kLeft, 3).pos, Vec2(-1.05, 0));
}

TEST_F(RefereeTest, NoGoalStraightFromTheKickOffTaker) {
  const int taker = player_index(Side::kLeft, 1);
  referee.on_touch(ref, taker, state);
  EXPECT_EQ(ref.mode, PlayMode::kPlayOn);
  state.ball.pos = {15.05, 0};
  EXPECT_EQ(referee.judge(state, ref), RefereeEvent::kNone);
  EXPECT_EQ(ref.score[0], 0);
  EXPECT_EQ(ref.disallowed_goals, 1);
  EXPECT_EQ(ref.mode, PlayMode::kGoalKick);
  EXPECT_EQ(ref.taker, Side::kRight);

  // After a teammate's touch the goal counts.
  referee.kick_off(state, ref, Side::kLeft);
  referee.on_touch(ref, taker, state);
  referee.on_touch(ref, player_index(Side::kLeft, 2), state);
  state.ball.pos = {15.05, 0};
  EXPECT_EQ(referee.judge(state, ref), RefereeEvent::kGoalLeft);
  EXPECT_EQ(ref.score[0], 1);
}

}  // namespace
}  // namespace horde::soccer
