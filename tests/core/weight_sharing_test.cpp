// Parameter sharing in the solo learners (core/learners/weight_array.h, TracedWeights::
// share_weights_of): two learners that share weights and take turns (begin_turn, update,
// end_turn) learn exactly what one learner learns from their interleaved steps, when λ = 0
// makes each trace hold only the current step (so the two traces are the one learner's).
// Off-PAC also asks for its preferences between turns, as an agent does when it acts: a
// turn must not reuse preferences computed before the other learner changed u. With λ > 0
// each learner's trace outlives the other's turns, and Greedy-GQ(λ) then follows a dense
// reference of Algorithm 1 on one θ and w with a trace per learner (its eᵀw over the w the
// other changed: begin_turn).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "core/learners/greedy_gq.h"
#include "core/learners/off_pac.h"
#include "core/rng.h"
#include "core/sparse_trace.h"
#include "core/sparse_vector.h"

namespace horde {
namespace {

constexpr Index kStates = 6, kActions = 3;

struct Step {
  SparseVector phi{2}, phi_next{2};
  Index action = 0;
  Real behaviour_prob = 0.5;
  Transition t;
};

// Random steps over 6 state features (two active, graded values), λ = λ' = 0, now and then a
// termination (γ' = 0).
std::vector<Step> random_steps(int n) {
  Rng rng = Rng::stream(5, "sharing");
  std::vector<Step> steps(n);
  auto fill = [&](SparseVector& v) {
    v.clear();
    const Index i = static_cast<Index>(rng.below(kStates - 1));
    v.push(i, static_cast<Real>(rng.uniform(0.5, 1.5)));
    v.push(i + 1, static_cast<Real>(rng.uniform(0.5, 1.5)));
  };
  for (Step& s : steps) {
    fill(s.phi);
    fill(s.phi_next);
    s.action = static_cast<Index>(rng.below(kActions));
    s.behaviour_prob = static_cast<Real>(rng.uniform(0.2, 0.9));
    s.t.rho = 1;
    s.t.interest = 1;
    s.t.gamma = Real(0.9);
    s.t.lambda = 0;
    s.t.reward = static_cast<Real>(rng.normal(0, 1));
    s.t.z = static_cast<Real>(rng.normal(0, 3));
    s.t.gamma_next = rng.uniform() < 0.1 ? Real(0) : Real(0.9);
    s.t.lambda_next = 0;
  }
  return steps;
}

void expect_same(std::span<const Real> a, std::span<const Real> b, const char* what) {
  ASSERT_EQ(a.size(), b.size());
  double largest = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a[i], b[i], 1e-10 * (1 + std::abs(b[i]))) << what << " " << i;
    largest = std::max(largest, std::abs(static_cast<double>(b[i])));
  }
  EXPECT_GT(largest, 0.01) << what << ": the weights moved";
}

GreedyGQParams greedy_params() {
  GreedyGQParams p;
  p.state_memory = kStates;
  p.actions = kActions;
  p.alpha_theta = Real(0.1);
  p.alpha_w = Real(0.05);
  p.trace.threshold = 0;
  return p;
}

TEST(WeightSharing, GreedyGQLearnersInTurnsLearnAsOneOnTheInterleavedSteps) {
  const std::vector<Step> steps = random_steps(60);
  GreedyGQ one(greedy_params()), a(greedy_params()), b(greedy_params());
  b.share_weights_of(a);
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const Step& s = steps[k];
    one.update(s.phi, s.action, s.behaviour_prob, s.phi_next, s.t);
    GreedyGQ& turn = k % 2 == 0 ? a : b;
    turn.begin_turn();
    turn.update(s.phi, s.action, s.behaviour_prob, s.phi_next, s.t);
    turn.end_turn();
  }
  expect_same(a.weights(), one.weights(), "theta");
  expect_same(a.correction_weights(), one.correction_weights(), "w");
  expect_same(b.weights(), one.weights(), "theta (b)");
  GreedyGQParams other = greedy_params();
  other.state_memory = kStates + 1;
  GreedyGQ bigger(other);
  EXPECT_THROW(bigger.share_weights_of(a), std::invalid_argument);
}

// Greedy-GQ(λ) as Algorithm 1 reads (greedy_gq.h), dense, on shared θ and w, with its own trace.
struct DenseGreedyGQ {
  std::vector<double>& theta;
  std::vector<double>& w;
  SparseTrace e{kStates * kActions, 2000, 0};
  double alpha_theta, alpha_w;

  double q(const SparseVector& phi, Index b) const {
    double sum = 0;
    for (std::size_t k = 0; k < phi.size(); ++k) sum += phi.value(k) * theta[phi.index(k) * kActions + b];
    return sum;
  }
  Index greedy(const SparseVector& phi) const {
    Index best = 0;
    for (Index b = 1; b < kActions; ++b)
      if (q(phi, b) > q(phi, best)) best = b;
    return best;
  }
  void update(const Step& s) {
    const Transition& t = s.t;
    const bool bootstrap = t.gamma_next != 0;
    const double rho = s.action == greedy(s.phi) ? 1 / static_cast<double>(s.behaviour_prob) : 0;
    const Index next = bootstrap ? greedy(s.phi_next) : 0;
    const double q_next = bootstrap ? q(s.phi_next, next) : 0;
    const double delta = t.reward + (1 - t.gamma_next) * t.z + t.gamma_next * q_next - q(s.phi, s.action);
    SparseVector sa(s.phi.size());  // φ(S, A) in weight space
    for (std::size_t k = 0; k < s.phi.size(); ++k) sa.push(s.phi.index(k) * kActions + s.action, s.phi.value(k));
    double w_phi = 0;
    for (std::size_t k = 0; k < sa.size(); ++k) w_phi += sa.value(k) * w[sa.index(k)];
    e.scale_and_add(static_cast<Real>(t.gamma * t.lambda * rho), sa, t.interest);
    double ew = 0;
    for (std::size_t k = 0; k < e.size(); ++k) ew += e.values()[k] * w[e.indices()[k]];
    for (std::size_t k = 0; k < e.size(); ++k) {
      theta[e.indices()[k]] += alpha_theta * delta * e.values()[k];
      w[e.indices()[k]] += alpha_w * delta * e.values()[k];
    }
    if (bootstrap)
      for (std::size_t k = 0; k < s.phi_next.size(); ++k)
        theta[s.phi_next.index(k) * kActions + next] -= alpha_theta * t.gamma_next * (1 - t.lambda_next) * ew * s.phi_next.value(k);
    for (std::size_t k = 0; k < sa.size(); ++k) w[sa.index(k)] -= alpha_w * w_phi * sa.value(k);
  }
};

TEST(WeightSharing, GreedyGQLearnersWithTracesFollowADenseReference) {
  std::vector<Step> steps = random_steps(200);
  Rng rng = Rng::stream(6, "greedy actions");
  for (Step& s : steps) {
    s.t.lambda = s.t.lambda_next = Real(0.8);
    s.t.gamma_next = s.t.gamma_next == 0 ? Real(0) : Real(0.9);
    s.behaviour_prob = Real(0.95);
  }
  GreedyGQ a(greedy_params()), b(greedy_params());
  b.share_weights_of(a);
  std::vector<double> theta(kStates * kActions, 0), w(kStates * kActions, 0);
  const GreedyGQParams p = greedy_params();
  DenseGreedyGQ ref_a{theta, w, {kStates * kActions, 2000, 0}, p.alpha_theta, p.alpha_w};
  DenseGreedyGQ ref_b{theta, w, {kStates * kActions, 2000, 0}, p.alpha_theta, p.alpha_w};
  std::size_t kept = 0;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    Step& s = steps[k];
    GreedyGQ& turn = k % 2 == 0 ? a : b;
    DenseGreedyGQ& ref = k % 2 == 0 ? ref_a : ref_b;
    // Mostly the greedy action (the trace lives on), now and then another (it is cut).
    s.action = rng.uniform() < 0.8 ? ref.greedy(s.phi) : static_cast<Index>(rng.below(kActions));
    turn.begin_turn();
    turn.update(s.phi, s.action, s.behaviour_prob, s.phi_next, s.t);
    turn.end_turn();
    ref.update(s);
    kept += turn.trace().size() > 2;
    if (s.t.gamma_next == 0) {  // an episode ends for this learner
      turn.start_episode();
      ref.e.clear();
    }
    const auto theta_now = a.weights();
    for (std::size_t i = 0; i < theta.size(); ++i) ASSERT_NEAR(theta_now[i], theta[i], 1e-9 * (1 + std::abs(theta[i]))) << "step " << k;
  }
  EXPECT_GT(kept, 40u);  // traces outlived the other learner's turns
  expect_same(a.correction_weights(), std::vector<Real>(w.begin(), w.end()), "w");
}

OffPACParams off_pac_params() {
  OffPACParams p;
  p.critic_memory = kStates;
  p.actor_state_memory = kStates;
  p.actions = kActions;
  p.alpha_v = Real(0.1);
  p.alpha_w = Real(0.01);
  p.alpha_u = Real(0.2);
  p.critic_trace.threshold = 0;
  p.actor_trace.threshold = 0;
  return p;
}

TEST(WeightSharing, OffPACLearnersInTurnsLearnAsOneOnTheInterleavedSteps) {
  const std::vector<Step> steps = random_steps(60);
  OffPAC one(off_pac_params()), a(off_pac_params()), b(off_pac_params());
  b.share_weights_of(a);
  std::vector<Real> preferences(kActions);
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const Step& s = steps[k];
    one.update(s.phi, s.phi_next, s.phi, s.action, s.behaviour_prob, s.t);
    OffPAC& turn = k % 2 == 0 ? a : b;
    turn.begin_turn();
    turn.update(s.phi, s.phi_next, s.phi, s.action, s.behaviour_prob, s.t);
    // The learner acts at the state of its next step (two steps on), before the other's turn.
    if (k + 2 < steps.size()) turn.preferences(steps[k + 2].phi, preferences);
    turn.end_turn();
  }
  expect_same(a.critic_weights(), one.critic_weights(), "v");
  expect_same(a.correction_weights(), one.correction_weights(), "w");
  expect_same(a.actor_weights(), one.actor_weights(), "u");
  expect_same(b.actor_weights(), one.actor_weights(), "u (b)");
}

}  // namespace
}  // namespace horde
