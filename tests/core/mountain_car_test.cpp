// Mountain Car dynamics against steps computed by hand from Sutton & Barto's equations (10.1).
#include "core/environments/mountain_car.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/check.h"

namespace horde {
namespace {

using ::testing::HasSubstr;

TEST(MountainCar, LayoutIsPositionVelocityAndThreeActions) {
  MountainCar car;
  EXPECT_EQ(car.name(), "mountain_car");
  EXPECT_EQ(car.num_actions(), 3u);
  EXPECT_EQ(car.signals().index("position"), 0u);
  EXPECT_EQ(car.signals().index("velocity"), 1u);
}

TEST(MountainCar, StartsInTheValleyAtRest) {
  MountainCar car;
  double sum = 0;
  const int episodes = 2000;
  for (int seed = 0; seed < episodes; ++seed) {
    const TimeStep& t = car.reset(seed);
    EXPECT_TRUE(t.first());
    EXPECT_EQ(t.reward, 0);
    EXPECT_EQ(t.discount, 1);
    EXPECT_GE(t.observation[0], -0.6);
    EXPECT_LT(t.observation[0], -0.4);
    EXPECT_EQ(t.observation[1], 0);
    sum += t.observation[0];
  }
  EXPECT_NEAR(sum / episodes, -0.5, 0.005);  // U[-0.6, -0.4): sd of the mean 0.0013
}

TEST(MountainCar, OneForwardStepFromTheBottom) {
  MountainCar car;
  car.reset(1);
  car.set_state(-0.5, 0);
  const TimeStep& t = car.step(MountainCar::kForward);
  // v = 0 + 0.001 - 0.0025 cos(-1.5) = 0.000823156995830743, x = -0.5 + v.
  EXPECT_NEAR(t.observation[1], 0.0008231569958307428, 1e-15);
  EXPECT_NEAR(t.observation[0], -0.49917684300416926, 1e-15);
  EXPECT_TRUE(t.mid());
  EXPECT_EQ(t.reward, -1);
  EXPECT_EQ(t.discount, 1);
}

TEST(MountainCar, VelocityIsBoundedBothWays) {
  MountainCar car;
  car.reset(1);
  car.set_state(-1.0, 0.07);  // 0.07 + 0.001 + 0.0025 * 0.98999 = 0.073475 -> 0.07
  const TimeStep& up = car.step(MountainCar::kForward);
  EXPECT_DOUBLE_EQ(up.observation[1], 0.07);
  EXPECT_NEAR(up.observation[0], -0.93, 1e-15);
  car.set_state(0.0, -0.07);  // -0.07 - 0.001 - 0.0025 = -0.0735 -> -0.07
  const TimeStep& down = car.step(MountainCar::kReverse);
  EXPECT_DOUBLE_EQ(down.observation[1], -0.07);
  EXPECT_NEAR(down.observation[0], -0.07, 1e-15);
}

TEST(MountainCar, LeftWallStopsTheCar) {
  MountainCar car;
  car.reset(1);
  car.set_state(-1.19, -0.05);  // v = -0.05 - 0.0025 cos(-3.57) = -0.0477259; x = -1.2377 -> -1.2
  const TimeStep& t = car.step(MountainCar::kCoast);
  EXPECT_EQ(t.observation[0], MountainCar::kMinPosition);
  EXPECT_EQ(t.observation[1], 0);
  EXPECT_TRUE(t.mid());
  // From rest at the wall, gravity (cos(-3.6) < 0) pushes right: v = 0.0025 * 0.896758.
  const TimeStep& next = car.step(MountainCar::kCoast);
  EXPECT_NEAR(next.observation[1], -0.0025 * std::cos(-3.6), 1e-15);
  EXPECT_GT(next.observation[0], MountainCar::kMinPosition);
}

TEST(MountainCar, ReachingTheRightBoundEndsTheEpisode) {
  MountainCar car;
  car.reset(1);
  car.set_state(0.45, 0.06);  // v = 0.0604525, x = 0.5104525 -> the goal
  const TimeStep& t = car.step(MountainCar::kForward);
  EXPECT_TRUE(t.last());
  EXPECT_TRUE(t.terminal());
  EXPECT_EQ(t.reward, -1);
  EXPECT_EQ(t.discount, 0);
  EXPECT_EQ(t.observation[0], MountainCar::kMaxPosition);
  EXPECT_NEAR(t.observation[1], 0.0604524832822674, 1e-15);
  EXPECT_EQ(car.episode_steps(), 1u);
}

TEST(MountainCar, StepLimitCutsTheEpisodeWithoutTerminating) {
  MountainCar car({.step_limit = 3});
  car.reset(4);
  EXPECT_TRUE(car.step(MountainCar::kCoast).mid());
  EXPECT_TRUE(car.step(MountainCar::kCoast).mid());
  const TimeStep& cut = car.step(MountainCar::kCoast);
  EXPECT_TRUE(cut.last());
  EXPECT_FALSE(cut.terminal());
  EXPECT_EQ(cut.discount, 1);  // a time limit is not a terminal: learners keep bootstrapping
  EXPECT_EQ(cut.reward, -1);
  EXPECT_TRUE(car.step(MountainCar::kCoast).first());  // dm_env: the next step starts an episode
  EXPECT_EQ(car.episode_steps(), 0u);
}

// The energy-pumping policy (throttle along the velocity) is a known good controller: it reaches
// the goal from every start in about 100-125 steps; coasting never does.
TEST(MountainCar, EnergyPumpingReachesTheGoalAndCoastingDoesNot) {
  MountainCar car({.step_limit = 1000});
  for (int seed = 0; seed < 20; ++seed) {
    const TimeStep* t = &car.reset(seed);
    while (!t->last()) t = &car.step(t->observation[1] >= 0 ? MountainCar::kForward : MountainCar::kReverse);
    EXPECT_TRUE(t->terminal()) << "seed " << seed;
    EXPECT_GE(car.episode_steps(), 80u) << "seed " << seed;
    EXPECT_LE(car.episode_steps(), 130u) << "seed " << seed;
  }
  const TimeStep* t = &car.reset(0);
  while (!t->last()) t = &car.step(MountainCar::kCoast);
  EXPECT_FALSE(t->terminal());
  EXPECT_EQ(car.episode_steps(), 1000u);
}

TEST(MountainCar, RejectsStatesOutsideTheBoundsAndBadActions) {
  MountainCar car;
  EXPECT_THROW(
      {
        try {
          car.set_state(-0.5, 0);
        } catch (const std::logic_error& e) {
          EXPECT_STREQ(e.what(), "MountainCar.set_state: before reset(seed)");
          throw;
        }
      },
      std::logic_error);
  car.reset(0);
  try {
    car.set_state(0.6, 0);
    FAIL() << "expected InvalidParameter";
  } catch (const InvalidParameter& e) {
    EXPECT_STREQ(e.what(), "MountainCar.set_state: position = 0.6: expected a value in [-1.2, 0.5]");
  }
  try {
    car.set_state(0, -0.08);
    FAIL() << "expected InvalidParameter";
  } catch (const InvalidParameter& e) {
    EXPECT_THAT(e.what(), HasSubstr("velocity = -0.08: expected a value in [-0.07, 0.07]"));
  }
  try {
    car.step(3);
    FAIL() << "expected InvalidParameter";
  } catch (const InvalidParameter& e) {
    EXPECT_STREQ(e.what(), "mountain_car.step: action = 3: expected a value in [0, 2]");
  }
}

}  // namespace
}  // namespace horde
