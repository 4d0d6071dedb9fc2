// Greedy-GQ(λ) learns Mountain Car (ALGORITHMS.md, "Checks with known outcomes"), in the float32
// build users run. Setup (the same as apps/examples/mountain_car.cpp): 8 tilings of 9×9 over
// (position, velocity) plus a bias, hashed into 4097 state features; α_θ = 0.1/9 (active
// features), α_w = 0.001·α_θ, λ = 0.9, replacing traces, γ = 1 inside an episode (the
// environment's discount), ε-greedy behaviour with ε = 0.05, so the data are off-policy for the
// greedy target and ρ = 0 cuts the trace after exploratory actions. Zero initial values are
// optimistic (every reward is −1), which drives early exploration. Episodes are cut at 5000
// steps for the learner and for the random policy it is compared with.
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "core/environments/mountain_car.h"
#include "core/features/tile_coder.h"
#include "core/learners/greedy_gq.h"
#include "core/policies/epsilon_greedy_policy.h"
#include "core/policies/uniform_policy.h"
#include "core/rng.h"

namespace horde {
namespace {

constexpr std::size_t kStepLimit = 5000;

TileCoder mountain_car_tiles() {
  TileCoderConfig config;
  config.input_count = 2;
  config.memory = 4097;
  config.groups = {{.variables = {{.input = 0, .min = MountainCar::kMinPosition, .max = MountainCar::kMaxPosition, .resolution = 9},
                                  {.input = 1, .min = -MountainCar::kMaxSpeed, .max = MountainCar::kMaxSpeed, .resolution = 9}},
                    .tilings = 8}};
  return TileCoder(config);
}

// Steps per episode of `episodes` learning episodes.
std::vector<std::size_t> learn(std::uint64_t seed, int episodes) {
  const TileCoder tiles = mountain_car_tiles();
  const Real alpha = Real(0.1) / static_cast<Real>(tiles.active_count());
  GreedyGQ learner({.state_memory = tiles.memory(), .actions = 3, .alpha_theta = alpha, .alpha_w = Real(0.001) * alpha,
                    .trace = {.cap = 2000, .threshold = Real(1e-6), .kind = TraceKind::replacing}});
  const EpsilonGreedyPolicy behaviour(3, Real(0.05));
  Rng rng = Rng::stream(seed, "behaviour");
  MountainCar car({.step_limit = kStepLimit});
  SparseVector phi = tiles.make_output(), phi_next = tiles.make_output();
  std::array<Real, 3> values{}, probs{};
  std::vector<std::size_t> steps;
  car.reset(seed);
  for (int episode = 0; episode < episodes; ++episode) {
    const TimeStep* t = episode == 0 ? &car.current() : &car.reset();
    learner.start_episode();
    tiles.encode(t->observation, phi);
    while (!t->last()) {
      learner.action_values(phi, values);
      const Index action = behaviour.sample(values, probs, rng);
      t = &car.step(action);
      tiles.encode(t->observation, phi_next);
      const Real lambda = Real(0.9);
      learner.update(phi, action, probs[action], phi_next,
                     {.gamma = 1, .lambda = lambda, .reward = static_cast<Real>(t->reward),
                      .gamma_next = static_cast<Real>(t->discount), .lambda_next = lambda});
      std::swap(phi, phi_next);
    }
    steps.push_back(car.episode_steps());
  }
  return steps;
}

double mean_of_last(const std::vector<std::size_t>& steps, std::size_t k) {
  double sum = 0;
  for (std::size_t i = steps.size() - k; i < steps.size(); ++i) sum += static_cast<double>(steps[i]);
  return sum / static_cast<double>(k);
}

double random_policy_mean_steps(std::uint64_t seed, int episodes) {
  MountainCar car({.step_limit = kStepLimit});
  const UniformPolicy random(3);
  Rng rng = Rng::stream(seed, "random policy");
  std::array<Real, 3> preferences{}, probs{};
  double sum = 0;
  car.reset(seed);
  for (int episode = 0; episode < episodes; ++episode) {
    const TimeStep* t = episode == 0 ? &car.current() : &car.reset();
    while (!t->last()) t = &car.step(random.sample(preferences, probs, rng));
    sum += static_cast<double>(car.episode_steps());
  }
  return sum / episodes;
}

TEST(GreedyGqMountainCar, LearnsToReachTheGoalFarFasterThanARandomPolicy) {
  const double random_mean = random_policy_mean_steps(7, 20);
  RecordProperty("random_policy_mean_steps", std::to_string(random_mean));
  EXPECT_GT(random_mean, 3000);  // measured 4.8e3: most random episodes hit the 5000-step limit
  for (std::uint64_t seed : {1, 2, 3}) {
    const std::vector<std::size_t> steps = learn(seed, 100);
    const double late = mean_of_last(steps, 20);
    RecordProperty("learner_mean_steps_last_20_seed_" + std::to_string(seed), std::to_string(late));
    EXPECT_LT(late, 300) << "seed " << seed;  // measured 130 .. 220
    EXPECT_LT(late, random_mean / 10) << "seed " << seed;
    EXPECT_GT(static_cast<double>(steps.front()), 2 * late) << "seed " << seed;  // it did have to learn
  }
}

TEST(GreedyGqMountainCar, SameSeedSameEpisodes) {
  EXPECT_EQ(learn(4, 10), learn(4, 10));
  EXPECT_NE(learn(4, 10), learn(5, 10));
}

}  // namespace
}  // namespace horde
