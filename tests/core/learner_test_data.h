// Shared fixtures of the learner tests: a 3-step episode over 4 weights with graded
// features, every scalar of the transition different from its default (ρ, I, γ, λ, r, z,
// γ', λ'), ending in a true termination (γ' = 0, so z is paid in full). The expected numbers
// in each test were computed by hand from ALGORITHMS.md (a few lines of dense arithmetic
// per step, done outside this code base) and are written here as literals.
#pragma once

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <initializer_list>
#include <span>
#include <utility>
#include <vector>

#include "core/learners/transition.h"
#include "core/sparse_vector.h"

namespace horde::test {

inline SparseVector features(std::initializer_list<std::pair<Index, Real>> entries) {
  SparseVector v(entries.size());
  for (auto [i, x] : entries) v.push(i, x);
  return v;
}

// φ0 = (1, .5, 0, 0), φ1 = (0, 1, 2, 0), φ2 = (0, 0, 1, 1), φ3 = (0, 0, 0, 3).
inline std::vector<SparseVector> episode_features() {
  return {features({{0, 1}, {1, 0.5}}), features({{1, 1}, {2, 2}}), features({{2, 1}, {3, 1}}), features({{3, 3}})};
}

inline Transition make_transition(Real rho, Real interest, Real gamma, Real lambda, Real reward, Real z,
                                  Real gamma_next, Real lambda_next) {
  Transition t;
  t.rho = rho;
  t.interest = interest;
  t.gamma = gamma;
  t.lambda = lambda;
  t.reward = reward;
  t.z = z;
  t.gamma_next = gamma_next;
  t.lambda_next = lambda_next;
  return t;
}

// The three transitions of the episode; the last one terminates (γ' = 0).
inline std::vector<Transition> episode_transitions() {
  return {make_transition(1.5, 0.8, 0.9, 0.7, 0.3, 5.0, 0.9, 0.6),
          make_transition(0.5, 1.0, 0.9, 0.6, -0.2, 1.0, 0.8, 0.5),
          make_transition(2.0, 0.5, 0.8, 0.5, 1.0, 2.0, 0.0, 0.5)};
}

inline void expect_near_all(std::span<const Real> actual, std::vector<double> expected, double tolerance = 1e-12) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(actual[i], expected[i], tolerance) << "entry " << i;
}

// e_i for i = 0..n-1 (0 where not stored).
template <class Trace>
std::vector<Real> dense_trace(const Trace& e, Index n) {
  std::vector<Real> out(n);
  for (Index i = 0; i < n; ++i) out[i] = e.value_at(i);
  return out;
}

}  // namespace horde::test
