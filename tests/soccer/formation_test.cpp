// Formation targets against hand-computed values (paper offsets exact), clamping, conflicts.
#include <gtest/gtest.h>

#include "soccer/formation.h"

namespace horde::soccer {
namespace {

class FormationTest : public ::testing::Test {
 protected:
  FormationTest() : field(p.field), formation(p.formation, field) {}
  Vec2 at(Role r, Vec2 ball) const {
    FormationInput in;
    in.ball = ball;
    return formation.target(r, in);
  }
  SimParams p;
  Field field;
  Formation formation;
};

void expect_near(Vec2 got, Vec2 want) {
  EXPECT_NEAR(got.x, want.x, 1e-9);
  EXPECT_NEAR(got.y, want.y, 1e-9);
}

TEST_F(FormationTest, PaperOffsetsAreExact) {
  const Vec2 b{3, -1};
  expect_near(at(Role::kSK, b), b);
  expect_near(at(Role::kFL, b), {3, 1});
  expect_near(at(Role::kFR, b), {3, -3});
  expect_near(at(Role::kEX1L, b), {3, 3});
  expect_near(at(Role::kEX1R, b), {3, -5});
  expect_near(at(Role::kST, b), {1, -1});
}

TEST_F(FormationTest, WingsAndBacksFollowTheLineFromTheHomeGoalToTheBall) {
  // Ball at the centre: H = (-15, 0), u = (1, 0), D = 15, spread t = 0.75.
  const Vec2 b{0, 0};
  expect_near(at(Role::kWM, b), {-4, 0});           // b - min(4, 7.5) u
  expect_near(at(Role::kWL, b), {-4, 3.5});         // wing width 5 + (3 - 5) 0.75
  expect_near(at(Role::kWR, b), {-4, -3.5});
  expect_near(at(Role::kBM, b), {-8, 0});           // b - min(8, 11.25) u
  expect_near(at(Role::kBL, b), {-8, 1.875});       // back width 3 + (1.5 - 3) 0.75
  expect_near(at(Role::kBR, b), {-8, -1.875});
  // Ball at (-9, 8): D = 10, u = (0.6, 0.8), n = (-0.8, 0.6), t = 0.5.
  const Vec2 c{-9, 8};
  expect_near(at(Role::kWM, c), {-9 - 4 * 0.6, 8 - 4 * 0.8});          // min(4, 5) = 4
  expect_near(at(Role::kBM, c), {-9 - 7.5 * 0.6, 8 - 7.5 * 0.8});      // min(8, 7.5) = 7.5
  expect_near(at(Role::kWL, c), {-14.5, 4.8 + 4 * 0.6});  // -11.4 - 4 * 0.8 kept 0.5 m off the line
  expect_near(at(Role::kBR, c), {-13.5 + 2.25 * 0.8, 2 - 2.25 * 0.6});  // back width 2.25
}

TEST_F(FormationTest, BlockerStandsOneMetreGoalSideOfTheClosestOpponent) {
  FormationInput in;
  in.ball = {0, 0};
  in.block_opponent = {-7, 6};
  in.has_block_opponent = true;
  expect_near(formation.target(Role::kEX1M, in), {-7 - 0.8, 6 - 0.6});  // towards H = (-15, 0)
}

TEST_F(FormationTest, GoalieOnTheLineTowardsTheBallAndStrikesInItsArea) {
  expect_near(at(Role::kGK, {0, 0}), {-14.5, 0});
  expect_near(at(Role::kGK, {-15, 9}), {-14.7, 0.5});  // u = (0, 1): on the line, 0.3 m inside
  EXPECT_TRUE(formation.goalie_should_strike({-13.5, 1}));
  EXPECT_TRUE(formation.goalie_should_strike({-12.8, 3.4}));  // penalty area grown by 0.5 m
  EXPECT_FALSE(formation.goalie_should_strike({-11, 0}));
}

TEST_F(FormationTest, TargetsStayInsideTheField) {
  expect_near(at(Role::kEX1L, {10, 9}), {10, 9.7});     // b + (0, 4) clamped to 10 - 0.3
  expect_near(at(Role::kEX1R, {14.9, -8}), {14.7, -9.7});
  const Vec2 back = at(Role::kBL, {-14, 2});             // near the home goal
  EXPECT_GE(back.x, -15 + p.formation.goal_line_margin - 1e-12);
  EXPECT_LE(std::abs(back.y), 9.7 + 1e-12);
  for (int r = 0; r < kRoleCount; ++r) {
    for (Vec2 b : {Vec2{-15, -10}, Vec2{15, 10}, Vec2{-15, 10}, Vec2{15, -10}, Vec2{0, 0}}) {
      const Vec2 t = at(static_cast<Role>(r), b);
      EXPECT_LE(std::abs(t.x), 14.7 + 1e-12);
      EXPECT_LE(std::abs(t.y), 9.7 + 1e-12);
    }
  }
}

TEST_F(FormationTest, ConflictOffsetWhenATeammateHoldsMyTarget) {
  const Vec2 target{-4, 0}, ball{0, 0};
  const Vec2 closer[] = {Vec2{-4.2, 0.5}};
  // The teammate is closer to the target and on its left: I shift 1.5 m to the right.
  expect_near(formation.resolve_conflict(target, {-8, 0}, closer, 1, ball), {-4, -1.5});
  // If I am the closer one, I keep the target.
  expect_near(formation.resolve_conflict(target, {-4, 0.1}, closer, 1, ball), target);
  // A teammate outside the conflict radius changes nothing.
  const Vec2 away[] = {Vec2{-6, 0}};
  expect_near(formation.resolve_conflict(target, {-8, 0}, away, 1, ball), target);
}

TEST_F(FormationTest, KeepClearMovesOutOfACircle) {
  expect_near(Formation::keep_clear({0.5, 0}, {0, 0}, 2), {2, 0});
  expect_near(Formation::keep_clear({3, 0}, {0, 0}, 2), {3, 0});
}

}  // namespace
}  // namespace horde::soccer
