// Off-policy prediction on the random walk (ALGORITHMS.md, "Checks with known outcomes"):
// data from a behaviour that goes left with probability 0.5, target left with probability 0.3.
// Features are tabular (one feature per state, index = the "state" signal), so the check is
// crisp: the λ-solution for the target policy (the fixed point of Π_μ T_π^λ, with Π_μ the
// projection weighted by the behaviour's state distribution) is then v_π itself, whatever λ
// and the weighting. The test computes that solution from the model, checks it is v_π (the
// gambler's-ruin formula), and checks that GTD(λ), GQ(λ) and emphatic TD(λ) come within 0.05.
// λ = 0.5 for all three; 20 000 behaviour episodes (about 180 000 steps) each. Step sizes were
// chosen so that the worst error over 20 seeds stays well inside 0.05: measured 0.033 for GTD(λ)
// (α_v = α_w = 0.002), 0.024 for ETD(λ) (α = 0.0005), 0.005 for GQ(λ) (α_θ = α_w = 0.005; with a
// fixed target and deterministic moves its only error left is the slow approach from zero).
#include "core/environments/random_walk.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>

#include "core/learners/emphatic_td.h"
#include "core/learners/gq_lambda.h"
#include "core/learners/gtd_lambda.h"
#include "core/policies/fixed_policy.h"
#include "core/rng.h"

namespace horde {
namespace {

constexpr std::size_t kStates = 5;        // non-terminal states 1..5; terminals 0 and 6
constexpr Index kMemory = kStates + 2;    // tabular: one weight per state, terminals included (never updated)
constexpr double kTargetLeft = 0.3;
constexpr double kBehaviourLeft = 0.5;

// The chain under a policy that goes left with probability `left`, over non-terminal states
// 1..n as rows 0..n-1: P among non-terminals, r the expected one-step reward (1 into the right end).
struct ChainModel {
  Eigen::MatrixXd P;
  Eigen::VectorXd r;
};

ChainModel chain(std::size_t n, double left) {
  ChainModel m{Eigen::MatrixXd::Zero(n, n), Eigen::VectorXd::Zero(n)};
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) m.P(i, i - 1) = left;
    if (i + 1 < n) m.P(i, i + 1) = 1 - left; else m.r(i) = 1 - left;
  }
  return m;
}

// The behaviour's on-policy state distribution: expected visits per episode from the start, normalised.
Eigen::VectorXd behaviour_distribution(std::size_t n, double left, std::size_t start) {
  const ChainModel b = chain(n, left);
  Eigen::VectorXd start_vector = Eigen::VectorXd::Zero(n);
  start_vector(start - 1) = 1;
  const Eigen::VectorXd visits = (Eigen::MatrixXd::Identity(n, n) - b.P.transpose()).lu().solve(start_vector);
  return visits / visits.sum();
}

// The TD(λ) fixed point for the target under weighting d (γ = 1 inside an episode):
// Φᵀ D (I − λP)⁻¹ (I − P) Φ w = Φᵀ D (I − λP)⁻¹ r.
Eigen::VectorXd lambda_solution(const Eigen::MatrixXd& Phi, const Eigen::VectorXd& d, const ChainModel& pi, double lambda) {
  const auto n = pi.P.rows();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd K = (I - lambda * pi.P).inverse();
  const Eigen::MatrixXd A = Phi.transpose() * d.asDiagonal() * K * (I - pi.P) * Phi;
  const Eigen::VectorXd b = Phi.transpose() * d.asDiagonal() * K * pi.r;
  return A.lu().solve(b);
}

// v_π(s) = (1 − (q/p)^s) / (1 − (q/p)^(n+1)), p = P(right): the gambler's ruin.
double gamblers_ruin(std::size_t s, std::size_t n, double left) {
  const double ratio = left / (1 - left);
  return (1 - std::pow(ratio, double(s))) / (1 - std::pow(ratio, double(n + 1)));
}

Eigen::VectorXd target_values() {
  const Eigen::MatrixXd Phi = Eigen::MatrixXd::Identity(kStates, kStates);
  return lambda_solution(Phi, behaviour_distribution(kStates, kBehaviourLeft, 3), chain(kStates, kTargetLeft), 0.5);
}

void tabular(double state, SparseVector& phi) {
  phi.clear();
  phi.push(static_cast<Index>(state));
}

TEST(RandomWalkModel, LambdaSolutionOfTabularFeaturesIsTheTrueValue) {
  const Eigen::MatrixXd Phi = Eigen::MatrixXd::Identity(kStates, kStates);
  const Eigen::VectorXd d = behaviour_distribution(kStates, kBehaviourLeft, 3);
  // Symmetric walk from the middle: 1, 2, 3, 2, 1 expected visits per episode (9 steps).
  EXPECT_NEAR(d(0), 1.0 / 9, 1e-12);
  EXPECT_NEAR(d(2), 3.0 / 9, 1e-12);
  for (double lambda : {0.0, 0.5, 0.9, 1.0}) {
    const Eigen::VectorXd w = lambda_solution(Phi, d, chain(kStates, kTargetLeft), lambda);
    for (std::size_t s = 1; s <= kStates; ++s)
      EXPECT_NEAR(w(s - 1), gamblers_ruin(s, kStates, kTargetLeft), 1e-12) << "lambda " << lambda << " state " << s;
  }
  EXPECT_NEAR(gamblers_ruin(3, kStates, kTargetLeft), 0.927027, 1e-6);  // (1 − (3/7)^3)/(1 − (3/7)^6)
}

// Runs `episodes` behaviour episodes; on_step(phi, action, rho, time_step, phi_next) learns.
template <class OnStep, class OnEpisode>
void run_behaviour(std::uint64_t seed, int episodes, OnEpisode on_episode, OnStep on_step) {
  RandomWalk walk({.states = kStates});
  Rng behaviour = Rng::stream(seed, "behaviour");
  SparseVector phi(1), phi_next(1);
  walk.reset(seed);
  for (int k = 0; k < episodes; ++k) {
    const TimeStep* t = k == 0 ? &walk.current() : &walk.reset();
    on_episode();
    tabular(t->observation[0], phi);
    while (!t->last()) {
      const Index action = behaviour.bernoulli(kBehaviourLeft) ? RandomWalk::kLeft : RandomWalk::kRight;
      const double rho = (action == RandomWalk::kLeft ? kTargetLeft / kBehaviourLeft
                                                      : (1 - kTargetLeft) / (1 - kBehaviourLeft));
      t = &walk.step(action);
      tabular(t->observation[0], phi_next);
      on_step(phi, action, static_cast<Real>(rho), *t, phi_next);
      std::swap(phi, phi_next);
    }
  }
}

Transition transition(Real rho, const TimeStep& t, Real lambda) {
  return {.rho = rho, .gamma = 1, .lambda = lambda, .reward = static_cast<Real>(t.reward),
          .gamma_next = static_cast<Real>(t.discount), .lambda_next = lambda};
}

double max_error(std::span<const Real> weights, const Eigen::VectorXd& expected) {
  double worst = 0;
  for (std::size_t s = 1; s <= kStates; ++s) worst = std::max(worst, std::abs(weights[s] - expected(s - 1)));
  return worst;
}

TEST(RandomWalkOffPolicy, GtdLambdaLearnsTheTargetsValues) {
  const Eigen::VectorXd expected = target_values();
  for (std::uint64_t seed : {1, 2}) {
    GTDLambda gtd({.memory = kMemory, .alpha_v = 0.002, .alpha_w = 0.002, .trace = {}});
    run_behaviour(seed, 20000, [&] { gtd.start_episode(); },
                  [&](const SparseVector& phi, Index, Real rho, const TimeStep& t, const SparseVector& phi_next) {
                    gtd.update(phi, phi_next, transition(rho, t, 0.5));
                  });
    const double error = max_error(gtd.weights(), expected);
    RecordProperty("max_error_seed_" + std::to_string(seed), std::to_string(error));
    EXPECT_LT(error, 0.05) << "seed " << seed;
    EXPECT_EQ(gtd.weights()[0], 0);  // terminals are never updated
    EXPECT_EQ(gtd.weights()[kStates + 1], 0);
  }
}

TEST(RandomWalkOffPolicy, EmphaticTdLambdaLearnsTheTargetsValues) {
  const Eigen::VectorXd expected = target_values();
  for (std::uint64_t seed : {1, 2}) {
    EmphaticTD etd({.memory = kMemory, .alpha = 0.0005, .trace = {}});
    run_behaviour(seed, 20000, [&] { etd.start_episode(); },
                  [&](const SparseVector& phi, Index, Real rho, const TimeStep& t, const SparseVector& phi_next) {
                    etd.update(phi, phi_next, transition(rho, t, 0.5));
                  });
    const double error = max_error(etd.weights(), expected);
    RecordProperty("max_error_seed_" + std::to_string(seed), std::to_string(error));
    EXPECT_LT(error, 0.05) << "seed " << seed;
  }
}

TEST(RandomWalkOffPolicy, GqLambdaLearnsTheTargetsActionValues) {
  // q_π(s, left) = v_π(s − 1), q_π(s, right) = v_π(s + 1), with v = 0 at the left terminal
  // and the reward 1 for stepping into the right one.
  const Eigen::VectorXd v = target_values();
  auto value = [&](std::size_t s) { return s == 0 ? 0.0 : s == kStates + 1 ? 1.0 : v(s - 1); };
  const std::array<Real, 2> target = {Real(kTargetLeft), Real(1 - kTargetLeft)};
  const FixedPolicy pi(target);
  for (std::uint64_t seed : {1, 2}) {
    GQLambda gq({.state_memory = kMemory, .actions = 2, .alpha_theta = 0.005, .alpha_w = 0.005, .trace = {}});
    run_behaviour(seed, 20000, [&] { gq.start_episode(); },
                  [&](const SparseVector& phi, Index action, Real rho, const TimeStep& t, const SparseVector& phi_next) {
                    gq.update(phi, action, pi.distribution(), phi_next, transition(rho, t, 0.5));
                  });
    double worst = 0;
    SparseVector phi(1);
    std::array<Real, 2> q{};
    for (std::size_t s = 1; s <= kStates; ++s) {
      tabular(double(s), phi);
      gq.action_values(phi, q);
      worst = std::max({worst, std::abs(q[RandomWalk::kLeft] - value(s - 1)), std::abs(q[RandomWalk::kRight] - value(s + 1))});
    }
    RecordProperty("max_error_seed_" + std::to_string(seed), std::to_string(worst));
    EXPECT_LT(worst, 0.05) << "seed " << seed;
  }
}

}  // namespace
}  // namespace horde
