// Off-PAC learns a target policy that reaches the goal of the continuous grid world from data of
// a uniformly random behaviour (ALGORITHMS.md, "Checks with known outcomes"). Parameters are
// ALGORITHMS.md's: γ = 0.99, λ = 0.4, α_v = 0.1/‖φ‖, α_w = 0, α_u = 0.001/‖φ‖, with ‖φ‖ read as
// the number of active (binary) features. One difference: 8 tilings of 10×10 over (x, y) plus
// a bias, not 10 tilings, because the tile coder takes a power of two (9 active features).
// The critic and the actor share these state features. The question's γ is 0.99 inside an
// episode and 0 at the goal (0.99 × the environment's discount); reward −1 per step.
//
// The paper's α_u is fast enough here: 100 000 behaviour steps (about 50 random episodes of
// ~1900 steps) suffice, so the test uses it unchanged. After learning, the target policy π (the
// Gibbs policy over the actor's preferences, sampled) runs alone from the start (0.1, 0.1).
#include "core/environments/continuous_grid_world.h"

#include <gtest/gtest.h>

#include <array>

#include "core/features/tile_coder.h"
#include "core/learners/off_pac.h"
#include "core/policies/uniform_policy.h"
#include "core/rng.h"

namespace horde {
namespace {

constexpr Index kActions = 4;
constexpr double kGamma = 0.99;
constexpr double kLambda = 0.4;
constexpr std::size_t kEvaluationLimit = 1000;  // steps per evaluation episode
constexpr int kEvaluationEpisodes = 20;

TileCoder grid_tiles() {
  TileCoderConfig config;
  config.input_count = 2;
  config.memory = 4097;
  config.groups = {{.variables = {{.input = 0, .min = 0, .max = 1, .resolution = 10},
                                  {.input = 1, .min = 0, .max = 1, .resolution = 10}},
                    .tilings = 8}};
  return TileCoder(config);
}

OffPAC make_learner(const TileCoder& tiles) {
  const Real active = static_cast<Real>(tiles.active_count());
  return OffPAC({.critic_memory = tiles.memory(), .actor_state_memory = tiles.memory(), .actions = kActions,
                 .alpha_v = Real(0.1) / active, .alpha_w = 0, .alpha_u = Real(0.001) / active,
                 .critic_trace = {}, .actor_trace = {}, .actor_decay = ActorTraceDecay::gamma_lambda,
                 .actor_lambda = std::nullopt});
}

// Learns from `steps` steps of the uniformly random behaviour (episodes cut at 5000 steps).
void learn_from_random_behaviour(OffPAC& learner, const TileCoder& tiles, std::uint64_t seed, long steps) {
  ContinuousGridWorld world({.step_limit = 5000});
  Rng behaviour = Rng::stream(seed, "behaviour");
  SparseVector phi = tiles.make_output(), phi_next = tiles.make_output();
  const Real behaviour_prob = Real(1) / kActions;
  const TimeStep* t = &world.reset(seed);
  learner.start_episode();
  tiles.encode(t->observation, phi);
  for (long k = 0; k < steps; ++k) {
    const auto action = static_cast<Index>(behaviour.below(kActions));
    t = &world.step(action);
    tiles.encode(t->observation, phi_next);
    learner.update(phi, phi_next, phi, action, behaviour_prob,
                   {.gamma = Real(kGamma), .lambda = Real(kLambda), .reward = static_cast<Real>(t->reward),
                    .gamma_next = static_cast<Real>(kGamma * t->discount), .lambda_next = Real(kLambda)});
    std::swap(phi, phi_next);
    if (t->last()) {
      t = &world.reset();
      learner.start_episode();
      tiles.encode(t->observation, phi);
    }
  }
}

struct Evaluation {
  double mean_steps;  // per episode, cut episodes counted at the limit
  int reached;        // episodes that ended in the goal
};

// Runs a policy alone from the start; choose(observation, rng) picks the action.
template <class Choose>
Evaluation evaluate(std::uint64_t seed, Choose choose) {
  ContinuousGridWorld world({.step_limit = kEvaluationLimit});
  Rng rng = Rng::stream(seed, "evaluation");
  Evaluation result{0, 0};
  world.reset(seed);
  for (int episode = 0; episode < kEvaluationEpisodes; ++episode) {
    const TimeStep* t = episode == 0 ? &world.current() : &world.reset();
    while (!t->last()) t = &world.step(choose(t->observation, rng));
    result.mean_steps += static_cast<double>(world.episode_steps()) / kEvaluationEpisodes;
    result.reached += t->terminal() ? 1 : 0;
  }
  return result;
}

TEST(OffPacGridWorld, TargetPolicyLearnedFromRandomBehaviourReachesTheGoal) {
  const UniformPolicy uniform(kActions);
  std::array<Real, kActions> scratch{}, probs{};
  const Evaluation random = evaluate(99, [&](std::span<const double>, Rng& rng) { return uniform.sample(scratch, probs, rng); });
  RecordProperty("random_policy_mean_steps", std::to_string(random.mean_steps));
  RecordProperty("random_policy_reached", std::to_string(random.reached));
  EXPECT_GT(random.mean_steps, 500);  // measured 840 (39% of 1000-step episodes reach the goal)
  EXPECT_LT(random.reached, kEvaluationEpisodes);

  const TileCoder tiles = grid_tiles();
  for (std::uint64_t seed : {1, 2}) {
    OffPAC learner = make_learner(tiles);
    learn_from_random_behaviour(learner, tiles, seed, 100000);
    SparseVector psi = tiles.make_output();
    const Evaluation target = evaluate(seed, [&](std::span<const double> observation, Rng& rng) {
      tiles.encode(observation, psi);
      learner.policy(psi, probs);
      return static_cast<Index>(rng.categorical(probs.data(), probs.size()));
    });
    RecordProperty("target_mean_steps_seed_" + std::to_string(seed), std::to_string(target.mean_steps));
    EXPECT_EQ(target.reached, kEvaluationEpisodes) << "seed " << seed;
    EXPECT_LT(target.mean_steps, 100) << "seed " << seed;  // measured 41 .. 53 over 8 seeds; straight line: 32
    EXPECT_LT(target.mean_steps, random.mean_steps / 5) << "seed " << seed;
  }
}

}  // namespace
}  // namespace horde
