// RUPEE as a learning-progress signal (ALGORITHMS.md, "Learning-progress monitors"): it falls as
// GTD(λ) converges on the off-policy random walk, and it grows while off-policy semi-gradient
// TD(0) diverges on Baird's counterexample. Defaults α_h = 5α, β₀ = α/30.
#include "core/monitors/rupee.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/environments/baird_counterexample.h"
#include "core/environments/random_walk.h"
#include "core/learners/gtd_lambda.h"
#include "core/rng.h"

namespace horde {
namespace {

struct RupeeTrace {
  std::vector<double> values;        // RUPEE after every step
  std::vector<Real> final_weights;   // the learner's v at the end
};

// GTD(0.5) with α_v = α_w = α on the 5-state walk, behaviour left 0.5, target left 0.3; tabular features.
RupeeTrace random_walk_rupee(std::uint64_t seed, double alpha, long steps) {
  RandomWalk walk;
  GTDLambda gtd({.memory = 7, .alpha_v = Real(alpha), .alpha_w = Real(alpha), .trace = {}});
  Rupee rupee({.memory = 7, .alpha = Real(alpha), .alpha_h = std::nullopt, .beta0 = std::nullopt});
  Rng behaviour = Rng::stream(seed, "behaviour");
  SparseVector phi(1), phi_next(1);
  RupeeTrace out;
  const TimeStep* t = &walk.reset(seed);
  phi.push(static_cast<Index>(t->observation[0]));
  for (long k = 0; k < steps; ++k) {
    const Index action = behaviour.bernoulli(0.5) ? RandomWalk::kLeft : RandomWalk::kRight;
    const Real rho = action == RandomWalk::kLeft ? Real(0.6) : Real(1.4);
    t = &walk.step(action);
    phi_next.clear();
    phi_next.push(static_cast<Index>(t->observation[0]));
    const Real delta = gtd.update(phi, phi_next, {.rho = rho, .gamma = 1, .lambda = Real(0.5), .reward = static_cast<Real>(t->reward),
                                                  .gamma_next = static_cast<Real>(t->discount), .lambda_next = Real(0.5)});
    out.values.push_back(rupee.update(delta, phi, gtd.trace()));
    std::swap(phi, phi_next);
    if (t->last()) {
      t = &walk.reset();
      gtd.start_episode();
      phi.clear();
      phi.push(static_cast<Index>(t->observation[0]));
    }
  }
  out.final_weights.assign(gtd.weights().begin(), gtd.weights().end());
  return out;
}

double mean(const std::vector<double>& x, std::size_t from, std::size_t to) {
  double sum = 0;
  for (std::size_t i = from; i < to; ++i) sum += x[i];
  return sum / static_cast<double>(to - from);
}

TEST(RupeeConvergence, FallsAsGtdConvergesOnTheRandomWalk) {
  constexpr long kSteps = 100000;
  for (std::uint64_t seed : {1, 2, 3}) {
    const RupeeTrace run = random_walk_rupee(seed, 0.01, kSteps);
    const double early = mean(run.values, 900, 1100);            // around step 1000
    const double late = mean(run.values, kSteps - 10000, kSteps);  // the last 10 000 steps
    RecordProperty("early_seed_" + std::to_string(seed), std::to_string(early));
    RecordProperty("late_seed_" + std::to_string(seed), std::to_string(late));
    EXPECT_GT(early, 0.1) << "seed " << seed;          // measured 0.18 .. 0.22
    EXPECT_LT(late, 0.2 * early) << "seed " << seed;   // measured 0.003 .. 0.014
    // ... and the learner has indeed converged: v_π(3) = (1 − (3/7)³)/(1 − (3/7)⁶) = 0.927.
    EXPECT_NEAR(run.final_weights[3], 0.927027, 0.05) << "seed " << seed;
  }
}

TEST(RupeeConvergence, GrowsWhileSemiGradientTdDivergesOnBaird) {
  using Baird = BairdCounterexample;
  GTDLambda td({.memory = 8, .alpha_v = Real(0.01), .alpha_w = 0, .trace = {}});  // α_w = 0: off-policy TD(0)
  td.set_weights(std::vector<Real>{1, 1, 1, 1, 1, 1, 10, 1});
  Rupee rupee({.memory = 8, .alpha = Real(0.01), .alpha_h = std::nullopt, .beta0 = std::nullopt});
  Baird baird;
  Rng behaviour = Rng::stream(5, "behaviour");
  SparseVector phi(2), phi_next(2);
  Baird::features(static_cast<std::size_t>(baird.reset(5).observation[0]), phi);
  std::vector<double> values;
  for (int k = 0; k < 3000; ++k) {
    const Index action = behaviour.bernoulli(Baird::kDashedProbability) ? Baird::kDashed : Baird::kSolid;
    const TimeStep& t = baird.step(action);
    Baird::features(static_cast<std::size_t>(t.observation[0]), phi_next);
    const Real gamma = static_cast<Real>(t.discount);
    const Real delta = td.update(phi, phi_next, {.rho = action == Baird::kSolid ? Real(7) : Real(0), .gamma = gamma,
                                                 .lambda = 0, .gamma_next = gamma, .lambda_next = 0});
    values.push_back(rupee.update(delta, phi, td.trace()));
    std::swap(phi, phi_next);
  }
  const double early = mean(values, 400, 600), late = mean(values, 2800, 3000);
  RecordProperty("early", std::to_string(early));
  RecordProperty("late", std::to_string(late));
  EXPECT_GT(late, 10 * early);
}

}  // namespace
}  // namespace horde
