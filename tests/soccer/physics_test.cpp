// Bodies, ball and skills: walking speed and response, rolling distance, kicks and their noise.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"
#include "soccer/ball.h"
#include "soccer/player.h"
#include "soccer/skills.h"

namespace horde::soccer {
namespace {

TEST(Walk, TenSecondsFromRestCoverFivePointNineToSevenPointOneMetres) {
  const SimParams p;
  const Gait gait(p.player, p.clock.cycle_seconds);
  PlayerBody body;
  BodyCommand forward;
  forward.velocity = {1.0, 0};  // asks for more than the gait gives
  for (int c = 0; c < 500; ++c) gait.step(body, forward);
  // First-order response: 0.7 (10 - 0.66 (1 - e^(-10/0.66))) = 6.54 m.
  EXPECT_NEAR(body.pos.x, 0.7 * (10 - 0.66 * (1 - std::exp(-10 / 0.66))), 0.03);
  EXPECT_GE(body.pos.x, 5.9);
  EXPECT_LE(body.pos.x, 7.1);
  EXPECT_NEAR(body.vel.x, 0.7, 0.001);
}

TEST(Walk, FullSpeedOnlyNearTheHeadingAndSlowerSidewaysAndBack) {
  const SimParams p;
  const Gait gait(p.player, p.clock.cycle_seconds);
  EXPECT_DOUBLE_EQ(gait.max_speed(0), 0.7);
  EXPECT_DOUBLE_EQ(gait.max_speed(deg(15)), 0.7);
  EXPECT_NEAR(gait.max_speed(deg(52.5)), 0.55, 1e-12);  // halfway between 15 and 90 degrees
  EXPECT_DOUBLE_EQ(gait.max_speed(deg(90)), 0.4);
  EXPECT_DOUBLE_EQ(gait.max_speed(kPi), 0.4);
  EXPECT_NEAR(norm(gait.limit({0, 1})), 0.4, 1e-12);
}

TEST(Walk, TurnsAtMostOnePointFiveRadiansPerSecondAndFallenBodiesStay) {
  const SimParams p;
  const Gait gait(p.player, p.clock.cycle_seconds);
  PlayerBody body;
  BodyCommand turn;
  turn.turn = 10;
  for (int c = 0; c < 50; ++c) gait.step(body, turn);  // 1 s
  EXPECT_NEAR(body.heading, 1.5, 1e-9);
  body.fallen_cycles = 3;
  BodyCommand go;
  go.velocity = {0.7, 0};
  const Vec2 before = body.pos;
  for (int c = 0; c < 3; ++c) gait.step(body, go);
  EXPECT_EQ(body.pos, before);
  EXPECT_FALSE(body.fallen());
}

TEST(Ball, RollDistanceIsAboutSpeedTimesTau) {
  const SimParams p;
  const BallPhysics physics(p.ball, p.clock.cycle_seconds);
  for (double v0 : {1.0, 3.0, 8.0}) {
    Ball ball;
    ball.vel = {v0, 0};
    int cycles = 0;
    while (ball.vel.x != 0 && cycles < 100000) {
      physics.roll(ball);
      ++cycles;
    }
    EXPECT_NEAR(ball.pos.x, v0 * 0.95, 0.02 * v0 * 0.95 + 0.02) << "v0 = " << v0;
    EXPECT_NEAR(ball.pos.x, physics.roll_distance(v0), 1e-9);
  }
  // speed_for_distance inverts the roll.
  for (double d : {0.5, 2.0, 8.0}) EXPECT_NEAR(physics.roll_distance(physics.speed_for_distance(d)), d, 0.01);
}

TEST(Kick, RollsTheWantedDistanceOnAverageWithTenPercentNoise) {
  const SimParams p;
  const BallPhysics physics(p.ball, p.clock.cycle_seconds);
  const Skills skills(p, physics);
  Rng rng(7);
  PlayerBody body;
  double sum = 0, sum2 = 0, angle_sum2 = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    Ball ball;
    ball.pos = {0.3, 0};
    ASSERT_TRUE(skills.kick(body, ball, 0, 5.0, rng));
    const double d = physics.roll_distance(norm(ball.vel));
    sum += d;
    sum2 += d * d;
    angle_sum2 += angle_of(ball.vel) * angle_of(ball.vel);
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 5.0, 0.06);
  EXPECT_NEAR(sd, 0.5, 0.04);
  EXPECT_NEAR(std::sqrt(angle_sum2 / n), deg(6), deg(0.4));
}

TEST(Kick, NeedsTheBallWithinReachAndInFront) {
  const SimParams p;
  const BallPhysics physics(p.ball, p.clock.cycle_seconds);
  const Skills skills(p, physics);
  Rng rng(1);
  PlayerBody body;
  Ball far_ball;
  far_ball.pos = {0.45, 0};
  EXPECT_FALSE(skills.kick(body, far_ball, 0, 5, rng));
  Ball behind;
  behind.pos = {-0.3, 0};
  EXPECT_FALSE(skills.kick(body, behind, 0, 5, rng));
  Ball ok;
  ok.pos = {0.43, 0};
  EXPECT_TRUE(skills.kick(body, ok, 0, 50, rng));  // clipped to 8 m
  EXPECT_LT(physics.roll_distance(norm(ok.vel)), 8 * 1.5);
  body.fallen_cycles = 10;
  Ball at_feet;
  at_feet.pos = {0.3, 0};
  EXPECT_FALSE(skills.kick(body, at_feet, 0, 5, rng));
}

TEST(Dribble, PushesTheBallAheadWithDirectionNoise) {
  const SimParams p;
  const BallPhysics physics(p.ball, p.clock.cycle_seconds);
  const Skills skills(p, physics);
  Rng rng(3);
  PlayerBody body;
  body.vel = {0.5, 0};
  double angle_sum2 = 0;
  for (int i = 0; i < 1000; ++i) {
    Ball ball;
    ball.pos = {0.25, 0};
    ASSERT_TRUE(skills.dribble_push(body, ball, rng));
    EXPECT_NEAR(norm(ball.vel), 1.4 * 0.5, 1e-12);
    angle_sum2 += angle_of(ball.vel) * angle_of(ball.vel);
  }
  EXPECT_NEAR(std::sqrt(angle_sum2 / 1000), deg(8), deg(0.6));
  Ball outside_cone;
  outside_cone.pos = {0.15, 0.2};  // 53 degrees off the heading
  EXPECT_FALSE(skills.dribble_push(body, outside_cone, rng));
}

}  // namespace
}  // namespace horde::soccer
