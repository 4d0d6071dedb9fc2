// Every learner against a naive implementation written straight from ALGORITHMS.md: dense
// weights, core/sparse_trace.h for e, every product computed in full each step. Thousands of
// random steps with the trace cap and threshold active, ρ = 0 cuts, terminations and episode
// restarts, so that the deferred updates, incremental eᵀw, evictions and renormalisations of
// the real learners are all exercised. Agreement to 1e-9 (relative) throughout.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/learners/emphatic_td.h"
#include "core/learners/gq_lambda.h"
#include "core/learners/greedy_gq.h"
#include "core/learners/gtd_lambda.h"
#include "core/learners/off_pac.h"
#include "core/learners/td_lambda.h"
#include "core/policies/argmax.h"
#include "core/rng.h"
#include "core/sparse_trace.h"
#include "tests/core/reference_gtd.h"

namespace horde {
namespace {

constexpr Index kStates = 40;  // state-feature memory
constexpr Index kActions = 3;
constexpr int kSteps = 6000;   // > the 4096 steps after which the deferred sums restart

using test::add;
using test::close;
using test::Dense;
using test::dot;
using test::ReferenceGTD;
using test::trace_add;
using test::trace_dot;

TraceParams small_trace() {
  TraceParams p;
  p.cap = 25;
  p.threshold = 1e-3;
  return p;
}

SparseVector state_action(const SparseVector& phi, Index a) {
  SparseVector out(phi.size());
  for (std::size_t k = 0; k < phi.size(); ++k) out.push(phi.index(k) * kActions + a, phi.value(k));
  return out;
}

// A random walk over features with graded values, and random step scalars.
struct Stream {
  Rng rng;
  std::vector<Index> active;
  SparseVector phi{8}, phi_next{8};
  explicit Stream(std::uint64_t seed) : rng(seed), active(8) {
    for (auto& i : active) i = static_cast<Index>(rng.below(kStates));
    fill(phi);
    advance();
  }
  void fill(SparseVector& out) {
    out.clear();
    std::vector<bool> seen(kStates, false);
    for (Index i : active) {
      if (seen[i]) continue;
      seen[i] = true;
      out.push(i, rng.bernoulli(0.6) ? 1.0 : rng.uniform(-1, 1));
    }
  }
  void advance() {  // phi <- phi_next, new phi_next
    for (auto& i : active)
      if (rng.bernoulli(0.25)) i = static_cast<Index>(rng.below(kStates));
    fill(phi_next);
  }
  void next() {
    phi.copy_from(phi_next);
    advance();
  }
  Transition transition() { return test::random_transition(rng, 0.03); }
};

TEST(LearnersAgainstReference, TDLambda) {
  TDLambdaParams p{kStates, 0.05, small_trace()};
  TDLambda td(p);
  Dense v(kStates, 0);
  SparseTrace e(kStates, p.trace.cap, p.trace.threshold);
  Stream s(1);
  for (int step = 0; step < kSteps; ++step) {
    const Transition t = s.transition();
    const double delta = t.reward + (1 - t.gamma_next) * t.z + t.gamma_next * dot(v, s.phi_next) - dot(v, s.phi);
    e.scale_and_add(t.gamma * t.lambda, s.phi, t.interest);
    trace_add(e, v, p.alpha * delta);
    ASSERT_NEAR(td.update(s.phi, s.phi_next, t), delta, 1e-9 * (1 + std::abs(delta))) << step;
    if (step % 97 == 0) {
      ASSERT_TRUE(close(td.weights(), v, step));
    }
    if (t.gamma_next == 0) {
      td.start_episode();
      e.clear();
    }
    s.next();
  }
  ASSERT_TRUE(close(td.weights(), v, kSteps));
  EXPECT_GT(td.trace().evictions(), 1000u);
}

TEST(LearnersAgainstReference, GTDLambda) {
  GTDLambdaParams p{kStates, 0.05, 0.02, small_trace()};
  GTDLambda gtd(p);
  ReferenceGTD ref(p);
  Stream s(2);
  for (int step = 0; step < kSteps; ++step) {
    const Transition t = s.transition();
    const double delta = ref.update(s.phi, s.phi_next, t);
    ASSERT_NEAR(gtd.update(s.phi, s.phi_next, t), delta, 1e-9 * (1 + std::abs(delta))) << step;
    if (step % 97 == 0) {
      ASSERT_TRUE(close(gtd.weights(), ref.v, step));
      ASSERT_TRUE(close(gtd.correction_weights(), ref.w, step));
    }
    if (t.gamma_next == 0) {
      gtd.start_episode();
      ref.e.clear();
    }
    s.next();
  }
  ASSERT_TRUE(close(gtd.weights(), ref.v, kSteps));
  ASSERT_TRUE(close(gtd.correction_weights(), ref.w, kSteps));
  EXPECT_GT(gtd.trace().evictions(), 1000u);
}

TEST(LearnersAgainstReference, EmphaticTD) {
  EmphaticTDParams p{kStates, 0.01, small_trace()};
  EmphaticTD etd(p);
  Dense v(kStates, 0);
  SparseTrace e(kStates, p.trace.cap, p.trace.threshold);
  double followon = 0, previous_rho = 0;
  Stream s(3);
  for (int step = 0; step < kSteps; ++step) {
    Transition t = s.transition();
    t.rho = t.rho > 1 ? 1.2 : t.rho;  // keep the follow-on trace bounded
    const double delta = t.reward + (1 - t.gamma_next) * t.z + t.gamma_next * dot(v, s.phi_next) - dot(v, s.phi);
    followon = previous_rho * t.gamma * followon + t.interest;
    const double emphasis = t.lambda * t.interest + (1 - t.lambda) * followon;
    e.scale_and_add(t.rho * t.gamma * t.lambda, s.phi, t.rho * emphasis);
    trace_add(e, v, p.alpha * delta);
    previous_rho = t.rho;
    ASSERT_NEAR(etd.update(s.phi, s.phi_next, t), delta, 1e-9 * (1 + std::abs(delta))) << step;
    ASSERT_NEAR(etd.emphasis(), emphasis, 1e-12 * (1 + emphasis)) << step;
    if (step % 97 == 0) {
      ASSERT_TRUE(close(etd.weights(), v, step));
    }
    if (t.gamma_next == 0) {
      etd.start_episode();
      e.clear();
      followon = previous_rho = 0;
    }
    s.next();
  }
  ASSERT_TRUE(close(etd.weights(), v, kSteps));
}

TEST(LearnersAgainstReference, GQLambda) {
  GQLambdaParams p{kStates, kActions, 0.05, 0.02, small_trace()};
  GQLambda gq(p);
  Dense th(kStates * kActions, 0), w(kStates * kActions, 0);
  SparseTrace e(kStates * kActions, p.trace.cap, p.trace.threshold);
  Stream s(4);
  const std::vector<Real> target = {0.2, 0.5, 0.3};
  for (int step = 0; step < kSteps; ++step) {
    const Transition t = s.transition();
    const Index a = static_cast<Index>(s.rng.below(kActions));
    double q_next = 0;
    for (Index b = 0; b < kActions; ++b) q_next += target[b] * dot(th, s.phi_next, kActions, b);
    const double delta = t.reward + (1 - t.gamma_next) * t.z + t.gamma_next * q_next - dot(th, s.phi, kActions, a);
    const double w_phi = dot(w, s.phi, kActions, a);
    e.scale_and_add(t.gamma * t.lambda * t.rho, state_action(s.phi, a), t.interest);
    const double ew = trace_dot(e, w);
    trace_add(e, th, p.alpha_theta * delta);
    for (Index b = 0; b < kActions; ++b)
      add(th, s.phi_next, -p.alpha_theta * t.gamma_next * (1 - t.lambda_next) * ew * target[b], kActions, b);
    trace_add(e, w, p.alpha_w * delta);
    add(w, s.phi, -p.alpha_w * w_phi, kActions, a);
    ASSERT_NEAR(gq.update(s.phi, a, target, s.phi_next, t), delta, 1e-9 * (1 + std::abs(delta))) << step;
    if (step % 97 == 0) {
      ASSERT_TRUE(close(gq.weights(), th, step));
      ASSERT_TRUE(close(gq.correction_weights(), w, step));
    }
    if (t.gamma_next == 0) {
      gq.start_episode();
      e.clear();
    }
    s.next();
  }
  ASSERT_TRUE(close(gq.weights(), th, kSteps));
  EXPECT_GT(gq.trace().evictions(), 1000u);
}

TEST(LearnersAgainstReference, GreedyGQ) {
  GreedyGQParams p{kStates, kActions, 0.05, 0.02, small_trace()};
  GreedyGQ gq(p);
  Dense th(kStates * kActions, 0), w(kStates * kActions, 0);
  SparseTrace e(kStates * kActions, p.trace.cap, p.trace.threshold);
  Stream s(5);
  auto greedy = [&](const SparseVector& phi) {
    Real q[kActions];
    for (Index b = 0; b < kActions; ++b) q[b] = static_cast<Real>(dot(th, phi, kActions, b));
    return argmax_lowest(q, kActions);
  };
  int cuts = 0;
  for (int step = 0; step < kSteps; ++step) {
    const Transition t = s.transition();
    const Index best = greedy(s.phi);
    const Index a = s.rng.bernoulli(0.7) ? best : static_cast<Index>(s.rng.below(kActions));
    const double b_prob = a == best ? 0.7 + 0.3 / kActions : 0.3 / kActions;
    const double rho = a == best ? 1 / b_prob : 0;
    cuts += rho == 0;
    const Index best_next = greedy(s.phi_next);
    const double delta = t.reward + (1 - t.gamma_next) * t.z + t.gamma_next * dot(th, s.phi_next, kActions, best_next) -
                         dot(th, s.phi, kActions, a);
    const double w_phi = dot(w, s.phi, kActions, a);
    e.scale_and_add(t.gamma * t.lambda * rho, state_action(s.phi, a), t.interest);
    const double ew = trace_dot(e, w);
    trace_add(e, th, p.alpha_theta * delta);
    add(th, s.phi_next, -p.alpha_theta * t.gamma_next * (1 - t.lambda_next) * ew, kActions, best_next);
    trace_add(e, w, p.alpha_w * delta);
    add(w, s.phi, -p.alpha_w * w_phi, kActions, a);
    ASSERT_NEAR(gq.update(s.phi, a, static_cast<Real>(b_prob), s.phi_next, t), delta, 1e-9 * (1 + std::abs(delta))) << step;
    ASSERT_NEAR(gq.last_rho(), rho, 1e-10 * rho);
    if (step % 97 == 0) {
      ASSERT_TRUE(close(gq.weights(), th, step));
      ASSERT_TRUE(close(gq.correction_weights(), w, step));
    }
    if (t.gamma_next == 0) {
      gq.start_episode();
      e.clear();
    }
    s.next();
  }
  ASSERT_TRUE(close(gq.weights(), th, kSteps));
  EXPECT_GT(cuts, 500);
}

TEST(LearnersAgainstReference, OffPAC) {
  OffPACParams p;
  p.critic_memory = kStates;
  p.actor_state_memory = kStates;
  p.actions = kActions;
  p.alpha_v = 0.05;
  p.alpha_w = 0.02;
  p.alpha_u = 0.02;
  p.critic_trace = small_trace();
  p.actor_trace = small_trace();
  OffPAC ac(p);
  Dense v(kStates, 0), w(kStates, 0), u(kStates * kActions, 0);
  SparseTrace ev(kStates, 25, 1e-3), eu(kStates * kActions, 25, 1e-3);
  Stream s(6);
  // Shorter: with ρ up to ~3 the actor-critic pair amplifies rounding differences (1e-18 at
  // first) by about 10x per 200 steps after 2000 steps; the other learners cover the restart
  // of the deferred sums at 4096 steps.
  constexpr int kOffPACSteps = 2500;
  for (int step = 0; step < kOffPACSteps; ++step) {
    const Transition t = s.transition();
    const SparseVector& psi = s.phi;  // the actor reuses the critic's state features
    double pref[kActions], pi[kActions], z = 0, largest = -1e300;
    for (Index b = 0; b < kActions; ++b) largest = std::max(largest, pref[b] = dot(u, psi, kActions, b));
    for (Index b = 0; b < kActions; ++b) z += pi[b] = std::exp(pref[b] - largest);
    for (double& x : pi) x /= z;
    const Index a = static_cast<Index>(s.rng.below(kActions));
    const double rho = pi[a] / (1.0 / kActions);
    const double delta = t.reward + (1 - t.gamma_next) * t.z + t.gamma_next * dot(v, s.phi_next) - dot(v, s.phi);
    const double w_phi = dot(w, s.phi);
    ev.scale_and_add(rho * t.gamma * t.lambda, s.phi, rho * t.interest);
    const double ew = trace_dot(ev, w);
    trace_add(ev, v, p.alpha_v * delta);
    add(v, s.phi_next, -p.alpha_v * t.gamma_next * (1 - t.lambda_next) * ew);
    trace_add(ev, w, p.alpha_w * delta);
    add(w, s.phi, -p.alpha_w * w_phi);
    SparseVector grad(psi.size() * kActions);
    for (std::size_t k = 0; k < psi.size(); ++k)
      for (Index b = 0; b < kActions; ++b) grad.push(psi.index(k) * kActions + b, psi.value(k) * ((b == a) - pi[b]));
    eu.scale_and_add(rho * t.gamma * t.lambda, grad, rho);
    trace_add(eu, u, p.alpha_u * delta);
    ASSERT_NEAR(ac.update(s.phi, s.phi_next, psi, a, Real(1.0 / kActions), t), delta, 1e-9 * (1 + std::abs(delta))) << step;
    ASSERT_NEAR(ac.last_rho(), rho, 1e-9 * rho);
    if (step % 97 == 0) {
      ASSERT_TRUE(close(ac.critic_weights(), v, step));
      ASSERT_TRUE(close(ac.actor_weights(), u, step));
    }
    if (t.gamma_next == 0) {
      ac.start_episode();
      ev.clear();
      eu.clear();
    }
    s.next();
  }
  ASSERT_TRUE(close(ac.critic_weights(), v, kOffPACSteps));
  ASSERT_TRUE(close(ac.correction_weights(), w, kOffPACSteps));
  ASSERT_TRUE(close(ac.actor_weights(), u, kOffPACSteps));
  EXPECT_GT(ac.actor_trace().evictions(), 10000u);
}

}  // namespace
}  // namespace horde
