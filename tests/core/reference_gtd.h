// GTD(λ) written straight from ALGORITHMS.md (dense weights, core/sparse_trace.h for e, every
// product in full), the plain twin of core/learners/gtd_lambda.h
// (tests/core/learners_reference_test.cpp, to 1e-9; tests/core/horde_test.cpp).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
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

}  // namespace horde::test
