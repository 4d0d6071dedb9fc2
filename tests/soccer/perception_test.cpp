// Vision cone, perception modes and the self-localisation error.
#include <gtest/gtest.h>

#include <cmath>

#include "soccer/game.h"
#include "soccer/perception.h"
#include "soccer/team.h"

namespace horde::soccer {
namespace {

GameState two_teams() {
  GameState s;
  s.team_size = 2;
  s.body(Side::kLeft, 0).pos = {-14, 0};
  s.body(Side::kLeft, 1).pos = {0, 0};
  s.body(Side::kRight, 0).pos = {14, 0};
  s.body(Side::kRight, 1).pos = {3, 1};
  for (int k = 0; k < 2; ++k) s.body(Side::kRight, k).heading = kPi;
  s.ball.pos = {2, 0.5};
  return s;
}

TEST(Perception, TheConeIsOneHundredTwentyDegreesWide) {
  const SimParams p;
  const BallPhysics ball(p.ball, p.clock.cycle_seconds);
  const Perception perception(p, ball);
  const Vec2 gaze{1, 0};
  EXPECT_TRUE(perception.in_cone({0, 0}, gaze, {1, 0.5}));
  EXPECT_TRUE(perception.in_cone({0, 0}, gaze, {1, 1.7}));    // 59.5 degrees
  EXPECT_FALSE(perception.in_cone({0, 0}, gaze, {1, 1.8}));   // 60.9 degrees
  EXPECT_FALSE(perception.in_cone({0, 0}, gaze, {-1, 0}));
}

TEST(Perception, NoiselessConeSeesExactlyWhatIsInFrontOnly) {
  SimParams p;
  p.perception.mode = PerceptionMode::kNoiselessCone;
  const BallPhysics ball(p.ball, p.clock.cycle_seconds);
  const Perception perception(p, ball);
  GameState s = two_teams();
  Rng rng(1);
  WorldModel wm;
  const int g = player_index(Side::kLeft, 1);
  perception.predict(s, g, wm);
  wm.head_pan = 0;
  s.cycle = 3;
  perception.see(s, g, wm, rng);
  EXPECT_EQ(wm.ball.pos, Vec2(2, 0.5));
  EXPECT_EQ(wm.ball.seen_cycle, 3);
  EXPECT_EQ(wm.opponents[1].pos, Vec2(3, 1));
  EXPECT_EQ(wm.opponents[0].pos, Vec2(14, 0));       // far but in the cone: no occlusion, no range limit
  EXPECT_EQ(wm.mates[0].pos_cycle, kNever);           // own goalie is behind
  // The right team sees the same field turned around: the ball at -(2, 0.5) in its frame.
  WorldModel right;
  const int r = player_index(Side::kRight, 1);
  perception.predict(s, r, right);
  perception.see(s, r, right, rng);
  EXPECT_EQ(right.ball.pos, Vec2(-2, -0.5));
  EXPECT_EQ(right.self_pos, Vec2(-3, -1));
  EXPECT_NEAR(right.self_heading, 0, 1e-12);
}

TEST(Perception, FullStateKnowsEverythingEveryCycle) {
  SimParams p;
  p.perception.mode = PerceptionMode::kFullState;
  p.clock.game_cycles = 500;
  GameOptions o;
  o.team_size = 4;
  Game game(p, team_preset("hand_tuned"), team_preset("swarm"), o);
  for (int c = 0; c < 400; ++c) game.step();
  const GameState& s = game.state();
  for (int k = 0; k < 4; ++k) {
    const WorldModel& wm = game.world_model(player_index(Side::kRight, k));
    // The models are one cycle behind the state they were built from (perception comes first).
    EXPECT_NEAR(distance(wm.ball.pos, -s.ball.pos), 0, 0.2);
    EXPECT_NEAR(distance(wm.self_pos, -s.body(Side::kRight, k).pos), 0, 0.02);
  }
}

TEST(Perception, SelfLocalisationErrorIsAnAr1WithTenCentimetresSd) {
  const SimParams p;  // realistic
  const BallPhysics ball(p.ball, p.clock.cycle_seconds);
  const Perception perception(p, ball);
  GameState s = two_teams();
  Rng rng(99);
  WorldModel wm;
  const int g = player_index(Side::kLeft, 1);
  double sum2 = 0, heading2 = 0, lag1 = 0;
  double previous = 0;
  const int n = 40000;
  for (int i = 0; i < n; ++i) {
    s.cycle = 3 * i;
    perception.see(s, g, wm, rng);
    sum2 += wm.pose_error.x * wm.pose_error.x;
    heading2 += wm.heading_error * wm.heading_error;
    lag1 += wm.pose_error.x * previous;
    previous = wm.pose_error.x;
  }
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.10, 0.01);
  EXPECT_NEAR(std::sqrt(heading2 / n), deg(2), deg(0.2));
  EXPECT_NEAR(lag1 / sum2, 0.95, 0.02);
  // What the agent sees is shifted by its own error: the ball belief is off by about the pose error.
  EXPECT_NEAR(distance(wm.ball.pos, s.ball.pos), norm(wm.pose_error), 0.1);
}

}  // namespace
}  // namespace horde::soccer
