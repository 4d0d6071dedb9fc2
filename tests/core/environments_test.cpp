// The environment interface (time steps, signal tables, seeding, auto-reset, errors) on every
// type of the environment registry, and the transitions of the small built-in environments:
// random walk, Baird's counterexample, the continuous grid world. Mountain Car's dynamics have
// their own file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/check.h"
#include "core/environments/baird_counterexample.h"
#include "core/environments/continuous_grid_world.h"
#include "core/environments/mountain_car.h"
#include "core/environments/random_walk.h"
#include "core/horde/builders.h"
#include "core/horde/experience_log.h"
#include "core/rng.h"

namespace horde {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

// ---- SignalTable ----

TEST(SignalTable, MapsNamesToSlots) {
  SignalTable t({"position", "velocity"});
  EXPECT_EQ(t.size(), 2u);
  EXPECT_EQ(t.index("velocity"), 1u);
  EXPECT_EQ(t.name(0), "position");
  EXPECT_EQ(t.find("speed"), std::nullopt);
}

TEST(SignalTable, UnknownNameListsTheKnownOnes) {
  SignalTable t({"position", "velocity"});
  try {
    t.index("speed");
    FAIL() << "expected std::out_of_range";
  } catch (const std::out_of_range& e) {
    EXPECT_STREQ(e.what(), "SignalTable: no signal \"speed\"; known signals: position, velocity");
  }
}

TEST(SignalTable, RejectsDuplicateAndEmptyNames) {
  try {
    SignalTable({"x", "y", "x"});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "SignalTable: signal \"x\" appears twice");
  }
  try {
    SignalTable({"x", ""});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "SignalTable: signal 1 has an empty name");
  }
}

// ---- The base class contract, through a minimal subclass ----

// Counts steps: observation "count"; the episode terminates when the count reaches `end`, and
// reports a truncation (a cut that is not a terminal) when it reaches `cut`.
class Counter final : public Environment {
 public:
  Counter(std::size_t end, std::size_t cut, std::size_t step_limit)
      : Environment("counter", SignalTable({"count"}), 2, step_limit), end_(end), cut_(cut) {}

 private:
  void begin_episode(Rng& rng) override {
    count_ = 0;
    observation()[0] = static_cast<double>(rng.below(1000));  // a draw, to check the seeding
  }
  Outcome transition(Index action, Rng&) override {
    ++count_;
    observation()[0] = static_cast<double>(count_);
    const bool terminal = count_ == end_;
    return {.reward = double(action), .discount = terminal ? 0.0 : 0.5, .terminal = terminal, .truncated = count_ == cut_};
  }
  std::size_t end_, cut_, count_ = 0;
};

TEST(EnvironmentBase, TerminalEndsTheEpisodeWithTheSubclassesDiscount) {
  Counter env(3, 0, 0);
  const TimeStep& first = env.reset(1);
  EXPECT_TRUE(first.first());
  EXPECT_EQ(first.reward, 0);
  EXPECT_EQ(first.discount, 1);
  const TimeStep& mid = env.step(1);
  EXPECT_TRUE(mid.mid());
  EXPECT_EQ(mid.reward, 1);
  EXPECT_EQ(mid.discount, 0.5);
  EXPECT_EQ(mid.observation[0], 1);
  env.step(0);
  const TimeStep& end = env.step(0);
  EXPECT_TRUE(end.terminal());
  EXPECT_EQ(env.episode_steps(), 3u);
  EXPECT_TRUE(env.step(1).first());  // ignored action, new episode
  EXPECT_EQ(env.episode_steps(), 0u);
}

TEST(EnvironmentBase, StepLimitAndTruncationEndWithoutATerminal) {
  Counter limited(100, 0, 2);
  limited.reset(1);
  limited.step(0);
  const TimeStep& cut = limited.step(0);
  EXPECT_TRUE(cut.last());
  EXPECT_FALSE(cut.terminal());
  EXPECT_EQ(cut.discount, 0.5);  // the discount is kept: a learner bootstraps through a cut
  Counter truncated(100, 2, 0);
  truncated.reset(1);
  truncated.step(0);
  EXPECT_TRUE(truncated.step(0).last());
  EXPECT_FALSE(truncated.current().terminal());
  Counter both(2, 0, 2);  // the limit falls on the terminal step: still a terminal
  both.reset(1);
  both.step(0);
  EXPECT_TRUE(both.step(0).terminal());
}

TEST(EnvironmentBase, ResetWithASeedRestartsTheStreamAndResetWithoutContinuesIt) {
  Counter env(3, 0, 0);
  const double a = env.reset(42).observation[0];
  const double b = env.reset().observation[0];
  EXPECT_EQ(env.reset(42).observation[0], a);
  EXPECT_EQ(env.reset().observation[0], b);
  EXPECT_NE(a, b);  // 1 chance in 1000 for a given seed; fixed here by the seed
  EXPECT_THROW(Counter(3, 0, 0).reset(), std::logic_error);
}

// ---- The interface, on every registered environment ----

// The one environment registry (core/horde/environment_types.cpp), keyed by `type:`: each entry
// is built from its parameters' defaults and the few a config must give. replay replays a small
// recording (tests/core/data/random_walk.hxp: `horde run configs/examples/random_walk.yaml
// run.steps=200 run.record.trajectory=true`); external declares two signals. soccer_roles
// registers itself from soccer/ and is tested there (tests/soccer/environment_test.cpp).
constexpr const char* kRecording = "tests/core/data/random_walk.hxp";

std::unique_ptr<Environment> make(const std::string& type) {
  const auto& entry = environment_types().at(type);
  Params p;
  for (const ParamSpec& spec : entry.params)
    if (spec.fallback) p.set(spec.name, *spec.fallback);
  if (type == "replay") p.set("file", std::string(kRecording));
  if (type == "external") {
    Params x, v;
    x.set("name", std::string("x"));
    v.set("name", std::string("v"));
    p.set("signals", std::vector<Params>{x, v});
  }
  return entry.build(p);
}

// The external environment has no dynamics of its own: Python or Horde::step(ts) feed its time
// steps (python/tests, tests/core/horde_test.cpp), so the tests that step one skip it after
// checking that it refuses to step itself.
bool skip_driven_from_outside(Environment& env) {
  if (!env.driven_from_outside()) return false;
  EXPECT_THROW(env.reset(7), std::logic_error);
  return true;
}

// The action at the current time step: the recorded one when the environment supplies its own
// (replay, an ActionSource), else a random one from `policy`. After a last step any action will
// do: the next step starts a new episode.
Index next_action(Environment& env, Rng& policy) {
  if (auto* source = dynamic_cast<ActionSource*>(&env)) return env.current().last() ? 0 : source->next_action().first;
  return static_cast<Index>(policy.below(env.num_actions()));
}

// Steps a trajectory runs: a recording holds about 210.
int trajectory_steps(const Environment& env) { return env.name() == "replay" ? 150 : 3000; }

class EveryEnvironment : public ::testing::TestWithParam<std::string> {};

// A seeded run of random (or recorded) actions, flattened: (type, reward, discount, observation...) per step.
std::vector<double> trajectory(Environment& env, std::uint64_t seed, int steps) {
  Rng policy = Rng::stream(seed, "test policy");
  std::vector<double> out;
  const TimeStep* t = &env.reset(seed);
  for (int k = 0; k < steps; ++k) {
    out.push_back(static_cast<double>(t->type));
    out.push_back(t->reward);
    out.push_back(t->discount);
    out.insert(out.end(), t->observation.begin(), t->observation.end());
    t = &env.step(next_action(env, policy));
  }
  return out;
}

TEST_P(EveryEnvironment, SameSeedSameTimeStepsAndDifferentSeedDifferent) {
  auto a = make(GetParam());
  auto b = make(GetParam());
  EXPECT_EQ(a->name(), GetParam());
  if (skip_driven_from_outside(*a)) GTEST_SKIP() << "external: time steps come from outside";
  const int n = trajectory_steps(*a);
  const auto first = trajectory(*a, 7, n);
  EXPECT_EQ(first, trajectory(*b, 7, n));  // another instance
  if (GetParam() == "replay") {
    // A recording replays the same whatever the seed; reading it consumes it, so a fresh
    // instance (not the same one reseeded) starts it again.
    EXPECT_EQ(first, trajectory(*make(GetParam()), 8, n));
    return;
  }
  EXPECT_EQ(first, trajectory(*a, 7, n));  // the same instance, reseeded
  EXPECT_NE(first, trajectory(*a, 8, n));
}

TEST_P(EveryEnvironment, ObservationViewsTheEnvironmentsBufferAndMatchesTheSignals) {
  auto env = make(GetParam());
  if (skip_driven_from_outside(*env)) GTEST_SKIP() << "external: time steps come from outside";
  Rng policy = Rng::stream(3, "test policy");
  const TimeStep& t = env->reset(3);
  EXPECT_EQ(t.observation.size(), env->signals().size());
  const double* buffer = t.observation.data();
  for (int k = 0; k < 100; ++k) {
    const TimeStep& next = env->step(next_action(*env, policy));
    EXPECT_EQ(&next, &t);                          // one time step object, reused
    EXPECT_EQ(next.observation.data(), buffer);    // one buffer, reused: no allocation per step
  }
}

TEST_P(EveryEnvironment, UseBeforeResetIsAnError) {
  auto env = make(GetParam());
  try {
    env->step(0);
    FAIL() << "expected std::logic_error";
  } catch (const std::logic_error& e) {
    EXPECT_EQ(std::string(e.what()), GetParam() + ": step() before reset(seed)");
  }
  try {
    env->reset();
    FAIL() << "expected std::logic_error";
  } catch (const std::logic_error& e) {
    EXPECT_EQ(std::string(e.what()), GetParam() + ": reset() before reset(seed): the random stream has no seed");
  }
}

TEST_P(EveryEnvironment, RejectsAnActionOutOfRange) {
  auto env = make(GetParam());
  if (skip_driven_from_outside(*env)) GTEST_SKIP() << "external: time steps come from outside";
  env->reset(0);
  const auto n = static_cast<Index>(env->num_actions());
  try {
    env->step(n);
    FAIL() << "expected InvalidParameter";
  } catch (const InvalidParameter& e) {
    EXPECT_EQ(std::string(e.what()), GetParam() + ".step: action = " + std::to_string(n) +
                                         ": expected a value in [0, " + std::to_string(n - 1) + "]");
  }
}

INSTANTIATE_TEST_SUITE_P(Registered, EveryEnvironment, ::testing::ValuesIn(environment_types().names()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

TEST(EnvironmentTypes, OneRegistryKeyedByTypeListsTheKnownOnes) {
  EXPECT_THAT(environment_types().names(),
              ElementsAre("random_walk", "baird", "mountain_car", "continuous_grid_world", "replay", "external"));
  try {
    environment_types().at("mountain-car");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "unknown environment type 'mountain-car' (known: random_walk, baird, mountain_car, "
                 "continuous_grid_world, replay, external)");
  }
}

// ---- Random walk ----

TEST(RandomWalk, WalkingLeftEndsAtTheLeftTerminalWithNoReward) {
  RandomWalk walk;  // 5 states, start 3
  const TimeStep* t = &walk.reset(0);
  EXPECT_EQ(walk.signals().index("state"), 0u);
  EXPECT_EQ(t->observation[0], 3);
  for (double expected : {2.0, 1.0}) {
    t = &walk.step(RandomWalk::kLeft);
    EXPECT_TRUE(t->mid());
    EXPECT_EQ(t->observation[0], expected);
    EXPECT_EQ(t->reward, 0);
    EXPECT_EQ(t->discount, 1);
  }
  t = &walk.step(RandomWalk::kLeft);
  EXPECT_TRUE(t->terminal());
  EXPECT_EQ(t->observation[0], 0);
  EXPECT_EQ(t->reward, 0);
  EXPECT_EQ(t->discount, 0);
}

TEST(RandomWalk, WalkingRightPaysOneAtTheRightTerminalThenRestarts) {
  RandomWalk walk({.states = 7});
  const TimeStep* t = &walk.reset(0);
  EXPECT_EQ(walk.start(), 4u);
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(walk.step(RandomWalk::kRight).mid());
  t = &walk.step(RandomWalk::kRight);
  EXPECT_TRUE(t->terminal());
  EXPECT_EQ(t->observation[0], 8);
  EXPECT_EQ(t->reward, 1);
  t = &walk.step(RandomWalk::kRight);  // ignored: a new episode starts
  EXPECT_TRUE(t->first());
  EXPECT_EQ(t->observation[0], 4);
  EXPECT_EQ(t->reward, 0);
  EXPECT_EQ(t->discount, 1);
}

TEST(RandomWalk, RejectsAStartOutsideTheChain) {
  try {
    RandomWalk({.states = 5, .start = 6});
    FAIL() << "expected InvalidParameter";
  } catch (const InvalidParameter& e) {
    EXPECT_STREQ(e.what(), "RandomWalk: start = 6: expected a value in [1, 5]");
  }
  EXPECT_THROW(RandomWalk({.states = 0}), InvalidParameter);
}

// ---- Baird's counterexample ----

TEST(Baird, FeaturesAreTheBooks) {
  // Upper state i: 2 at i, 1 at 7; the lower state (6): 1 at 6, 2 at 7.
  const std::array<std::array<double, 8>, 7> book = {{{2, 0, 0, 0, 0, 0, 0, 1},
                                                      {0, 2, 0, 0, 0, 0, 0, 1},
                                                      {0, 0, 2, 0, 0, 0, 0, 1},
                                                      {0, 0, 0, 2, 0, 0, 0, 1},
                                                      {0, 0, 0, 0, 2, 0, 0, 1},
                                                      {0, 0, 0, 0, 0, 2, 0, 1},
                                                      {0, 0, 0, 0, 0, 0, 1, 2}}};
  SparseVector phi(2);
  for (std::size_t s = 0; s < 7; ++s) {
    BairdCounterexample::features(s, phi);
    EXPECT_EQ(phi.size(), 2u);
    std::array<double, 8> dense{};
    for (std::size_t k = 0; k < phi.size(); ++k) dense[phi.index(k)] = phi.value(k);
    EXPECT_EQ(dense, book[s]) << "state " << s;
    for (std::size_t k = 0; k < 8; ++k) EXPECT_EQ(BairdCounterexample::feature(s, k), book[s][k]);
  }
}

TEST(Baird, SolidGoesToTheLowerStateAndDashedToAnUpperOneUniformly) {
  BairdCounterexample baird;
  const TimeStep* t = &baird.reset(11);
  std::array<int, 7> counts{};
  const int draws = 60000;
  for (int k = 0; k < draws; ++k) {
    t = &baird.step(BairdCounterexample::kSolid);
    EXPECT_EQ(t->observation[0], 6);
    t = &baird.step(BairdCounterexample::kDashed);
    ++counts[static_cast<std::size_t>(t->observation[0])];
    EXPECT_TRUE(t->mid());
    EXPECT_EQ(t->reward, 0);
    EXPECT_EQ(t->discount, 0.99);
  }
  EXPECT_EQ(counts[6], 0);
  for (int s = 0; s < 6; ++s) EXPECT_NEAR(counts[s] / double(draws), 1.0 / 6, 0.01) << "state " << s;  // sd 0.0015
}

TEST(Baird, StartsUniformlyAndNeverEnds) {
  BairdCounterexample baird;
  std::array<int, 7> counts{};
  for (int seed = 0; seed < 7000; ++seed) ++counts[static_cast<std::size_t>(baird.reset(seed).observation[0])];
  for (int s = 0; s < 7; ++s) EXPECT_NEAR(counts[s] / 7000.0, 1.0 / 7, 0.02) << "state " << s;  // sd 0.004
  Rng behaviour(5);
  for (int k = 0; k < 10000; ++k)
    EXPECT_FALSE(baird.step(behaviour.bernoulli(BairdCounterexample::kDashedProbability) ? 0 : 1).last());
}

// ---- Continuous grid world ----

TEST(ContinuousGridWorld, MovesAFixedStepAndTheWallsClamp) {
  ContinuousGridWorld world({.noise_sd = 0});
  const TimeStep* t = &world.reset(0);
  EXPECT_EQ(world.num_actions(), 4u);
  EXPECT_EQ(world.signals().index("y"), 1u);
  EXPECT_EQ(t->observation[0], 0.1);
  EXPECT_EQ(t->observation[1], 0.1);
  t = &world.step(ContinuousGridWorld::kNorth);
  EXPECT_DOUBLE_EQ(t->observation[1], 0.15);
  t = &world.step(ContinuousGridWorld::kEast);
  EXPECT_DOUBLE_EQ(t->observation[0], 0.15);
  t = &world.step(ContinuousGridWorld::kSouth);
  EXPECT_DOUBLE_EQ(t->observation[1], 0.1);
  EXPECT_EQ(t->reward, -1);
  EXPECT_EQ(t->discount, 1);
  for (int k = 0; k < 4; ++k) t = &world.step(ContinuousGridWorld::kWest);  // 0.15 - 0.2 -> 0
  EXPECT_EQ(t->observation[0], 0);
  EXPECT_TRUE(t->mid());
}

TEST(ContinuousGridWorld, EnteringTheTopRightCornerEndsTheEpisode) {
  ContinuousGridWorld world({.noise_sd = 0, .start_x = 0.88, .start_y = 0.95});
  world.reset(0);
  const TimeStep& t = world.step(ContinuousGridWorld::kEast);  // x 0.93 >= 0.9, y 0.95 >= 0.9
  EXPECT_TRUE(t.terminal());
  EXPECT_EQ(t.reward, -1);
  EXPECT_EQ(t.discount, 0);
  EXPECT_TRUE(world.in_goal(0.9, 0.9));
  EXPECT_FALSE(world.in_goal(0.89, 0.95));
}

TEST(ContinuousGridWorld, StraightToTheGoalTakesThirtyTwoSteps) {
  // From (0.1, 0.1) without noise: 16 steps east reach x = 0.9, then 16 north reach y = 0.9.
  ContinuousGridWorld world({.noise_sd = 0});
  const TimeStep* t = &world.reset(0);
  while (!t->last()) t = &world.step(t->observation[0] < 0.9 - 1e-9 ? ContinuousGridWorld::kEast : ContinuousGridWorld::kNorth);
  EXPECT_EQ(world.episode_steps(), 32u);
}

TEST(ContinuousGridWorld, NoiseIsGaussianWithTheGivenSd) {
  ContinuousGridWorld world({.noise_sd = 0.01, .start_x = 0.5, .start_y = 0.5});
  double sum = 0, sum_sq = 0, sum_y = 0;
  const int n = 4000;
  world.reset(9);
  for (int k = 0; k < n; ++k) {
    const TimeStep& t = world.step(ContinuousGridWorld::kNorth);
    const double dx = t.observation[0] - 0.5;
    sum += dx;
    sum_sq += dx * dx;
    sum_y += t.observation[1] - 0.55;
    world.reset();
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0, 0.001);                                 // sd of the mean 0.00016
  EXPECT_NEAR(std::sqrt(sum_sq / n - mean * mean), 0.01, 0.0005);
  EXPECT_NEAR(sum_y / n, 0, 0.001);
}

TEST(ContinuousGridWorld, RejectsAStartInTheGoal) {
  try {
    ContinuousGridWorld({.start_x = 0.95, .start_y = 0.95});
    FAIL() << "expected InvalidParameter";
  } catch (const InvalidParameter& e) {
    EXPECT_THAT(e.what(), HasSubstr("ContinuousGridWorld: the start (0.950000, 0.950000) lies in the goal region"));
  }
  try {
    ContinuousGridWorld({.noise_sd = -1});
    FAIL() << "expected InvalidParameter";
  } catch (const InvalidParameter& e) {
    EXPECT_STREQ(e.what(), "ContinuousGridWorld: noise_sd = -1: expected a finite value >= 0");
  }
}

}  // namespace
}  // namespace horde
