// GTD(λ) written straight from ALGORITHMS.md (dense weights, core/sparse_trace.h for e, every
// product in full), and the run that compares the learner's held path
// (core/learners/held_features.h) with it on features as a tile coder gives them. Shared by the
// double build (tests/core/learners_reference_test.cpp, to 1e-9) and the float build
// (tests/core_f32/held_features_test.cpp).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "core/learners/gtd_lambda.h"
#include "core/rng.h"
#include "core/sparse_trace.h"

namespace horde::test {

using Dense = std::vector<double>;

inline double dot(const Dense& w, const SparseVector& phi, Index stride = 1, Index offset = 0) {
  double s = 0;
  for (std::size_t k = 0; k < phi.size(); ++k) s += w[phi.index(k) * stride + offset] * phi.value(k);
  return s;
}
inline void add(Dense& w, const SparseVector& phi, double c, Index stride = 1, Index offset = 0) {
  for (std::size_t k = 0; k < phi.size(); ++k) w[phi.index(k) * stride + offset] += c * phi.value(k);
}
inline double trace_dot(const SparseTrace& e, const Dense& w) {
  double s = 0;
  for (std::size_t k = 0; k < e.size(); ++k) s += e.values()[k] * w[e.indices()[k]];
  return s;
}
inline void trace_add(const SparseTrace& e, Dense& w, double c) {
  for (std::size_t k = 0; k < e.size(); ++k) w[e.indices()[k]] += c * e.values()[k];
}

// |actual_i − expected_i| <= tolerance·(1 + |expected_i|) for every i.
inline ::testing::AssertionResult close(std::span<const Real> actual, const Dense& expected, int step,
                                        double tolerance = 1e-9) {
  if (actual.size() != expected.size()) return ::testing::AssertionFailure() << "size";
  for (std::size_t i = 0; i < expected.size(); ++i)
    if (std::abs(actual[i] - expected[i]) > tolerance * (1 + std::abs(expected[i])))
      return ::testing::AssertionFailure() << "step " << step << " weight " << i << ": " << actual[i]
                                           << " != " << expected[i];
  return ::testing::AssertionSuccess();
}

struct ReferenceGTD {
  double alpha_v, alpha_w;
  Dense v, w;
  SparseTrace e;
  explicit ReferenceGTD(const GTDLambdaParams& p)
      : alpha_v(p.alpha_v), alpha_w(p.alpha_w), v(p.memory, 0), w(p.memory, 0), e(p.memory, p.trace.cap, p.trace.threshold) {}
  double update(const SparseVector& phi, const SparseVector& phi_next, const Transition& t) {  // returns δ
    const double delta = t.reward + (1 - t.gamma_next) * t.z + t.gamma_next * dot(v, phi_next) - dot(v, phi);
    const double w_phi = dot(w, phi);
    e.scale_and_add(t.rho * t.gamma * t.lambda, phi, t.rho * t.interest);
    const double ew = trace_dot(e, w);
    trace_add(e, v, alpha_v * delta);
    add(v, phi_next, -alpha_v * t.gamma_next * (1 - t.lambda_next) * ew);
    trace_add(e, w, alpha_w * delta);
    add(w, phi, -alpha_w * w_phi);
    return delta;
  }
};

// Random step scalars: ρ ∈ {0.5, 1, 2} (0 with probability cut: a cut of the trace), I ∈ {1, 0.5},
// γ = 0.95, λ ∈ {0.9, 0.6}, r ~ N(0, 1), z ~ N(0, 3), γ' = 0 (a termination) with probability cut.
inline Transition random_transition(Rng& rng, double cut) {
  Transition t;
  const Real rhos[] = {0.5, 1, 1, 2};
  t.rho = rng.bernoulli(cut) ? Real(0) : rhos[rng.below(4)];
  t.interest = rng.bernoulli(0.8) ? Real(1) : Real(0.5);
  t.gamma = Real(0.95);
  t.lambda = rng.bernoulli(0.5) ? Real(0.9) : Real(0.6);
  t.reward = static_cast<Real>(rng.normal(0, 1));
  t.z = static_cast<Real>(rng.normal(0, 3));
  t.gamma_next = rng.bernoulli(cut) ? Real(0) : Real(0.95);
  t.lambda_next = rng.bernoulli(0.5) ? Real(0.9) : Real(0.6);
  return t;
}

// Features as a tile coder gives them: each of 10 positions keeps its index until a random walk
// replaces it (one in five per step), values > 0, so that GTD(λ) holds φ on most steps. Now and
// then an index twice or a negative value, which it cannot hold, and ρ = 0 cuts and
// terminations, which release everything.
struct PositionalStream {
  static constexpr std::size_t kActive = 10;
  Index memory;
  Rng rng;
  bool graded;  // values other than 1
  std::vector<Index> index;
  std::vector<double> value;
  SparseVector phi{kActive}, phi_next{kActive};
  PositionalStream(Index memory, std::uint64_t seed, bool graded)
      : memory(memory), rng(seed), graded(graded), index(kActive), value(kActive, 1) {
    for (std::size_t k = 0; k < kActive; ++k) index[k] = unused();
    fill(phi);
    advance();
  }
  Index unused() {  // an index no position holds
    for (;;) {
      const auto i = static_cast<Index>(rng.below(memory));
      if (std::find(index.begin(), index.end(), i) == index.end()) return i;
    }
  }
  void fill(SparseVector& out) {
    out.clear();
    for (std::size_t k = 0; k < kActive; ++k) out.push(index[k], static_cast<Real>(value[k]));
  }
  void advance() {
    for (std::size_t k = 0; k < kActive; ++k) {
      if (!rng.bernoulli(0.2)) continue;
      index[k] = unused();
      value[k] = graded && rng.bernoulli(0.3) ? rng.uniform(0.25, 2) : 1.0;
    }
    if (rng.bernoulli(0.01)) index[rng.below(kActive)] = index[rng.below(kActive)];  // an index twice
    if (rng.bernoulli(0.01)) value[rng.below(kActive)] = -0.5;
    fill(phi_next);
  }
  void next() {
    phi.copy_from(phi_next);
    advance();
  }
  Transition transition() { return random_transition(rng, 0.02); }
};

struct HeldCase {
  const char* name;
  std::size_t cap;
  double threshold;
  bool graded;      // values other than 1
  bool read_trace;  // compare e after every step (the learner releases and holds again every step)
};

// GTDLambda and ReferenceGTD on one PositionalStream: δ and vᵀφ' after every step, the weights
// every 97 steps, e every step when asked, all within tolerance·(1 + |expected|); most steps
// held; evictions when the cap binds.
inline void expect_held_gtd_matches_reference(const HeldCase& c, double tolerance) {
  constexpr Index kMemory = 40;
  constexpr int kSteps = 6000;  // > the 4096 steps after which the trace's deferred sums restart
  GTDLambdaParams p{kMemory, Real(0.01), Real(0.005), {}};
  p.trace.cap = c.cap;
  p.trace.threshold = static_cast<Real>(c.threshold);
  GTDLambda gtd(p);
  ReferenceGTD ref(p);
  PositionalStream s(kMemory, 11, c.graded);
  for (int step = 0; step < kSteps; ++step) {
    const Transition t = s.transition();
    const double delta = ref.update(s.phi, s.phi_next, t);
    ASSERT_NEAR(gtd.update(s.phi, s.phi_next, t), delta, tolerance * (1 + std::abs(delta))) << step;
    const double v_next = dot(ref.v, s.phi_next);  // for a held φ' it comes from the held sums
    ASSERT_NEAR(gtd.predict(s.phi_next), v_next, tolerance * (1 + std::abs(v_next))) << step;
    if (c.read_trace) {
      const LazyTrace& e = gtd.trace();
      for (Index i = 0; i < kMemory; ++i) {
        const double expected = ref.e.value_at(i);
        ASSERT_NEAR(e.value_at(i), expected, tolerance * (1 + std::abs(expected))) << "step " << step << " e_" << i;
      }
    }
    if (step % 97 == 0) {
      ASSERT_TRUE(close(gtd.weights(), ref.v, step, tolerance));
      ASSERT_TRUE(close(gtd.correction_weights(), ref.w, step, tolerance));
    }
    if (t.gamma_next == 0) {
      gtd.start_episode();
      ref.e.clear();
    }
    s.next();
  }
  ASSERT_TRUE(close(gtd.weights(), ref.v, kSteps, tolerance));
  ASSERT_TRUE(close(gtd.correction_weights(), ref.w, kSteps, tolerance));
  EXPECT_GT(gtd.held_steps(), kSteps * 6 / 10u);  // the held path did most of the work
  if (c.cap < 100 && c.threshold < 0.1) {  // a high threshold keeps the trace under the cap most of the time
    EXPECT_GT(gtd.trace().evictions(), 1000u);
  }
}

}  // namespace horde::test
