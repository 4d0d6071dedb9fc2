#include "core/monitors/rupee.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/check.h"
#include "core/rng.h"
#include "learner_test_data.h"

namespace horde {
namespace {

using test::features;
using testing::HasSubstr;
using testing::ThrowsMessage;

TraceParams exact_trace() {
  TraceParams p;
  p.threshold = 0;
  return p;
}

// h += α_h(δe − (hᵀφ)φ), τ = (1−β₀)τ + β₀, β = β₀/τ, d̄ = (1−β)d̄ + βδe, RUPEE = sqrt|hᵀd̄|,
// with α_h = .5, β₀ = .2, e = .5e + φ, φ0 = (1, .5, 0, 0), φ1 = (0, 1, 2, 0), φ2 = (0, 0, 1, 1),
// δ = 1, -.5, 2.
TEST(Rupee, ThreeHandComputedSteps) {
  RupeeParams p;
  p.memory = 4;
  p.alpha = 0.1;
  p.alpha_h = 0.5;
  p.beta0 = 0.2;
  Rupee rupee(p);
  LazyTrace e(4, exact_trace());
  const std::vector<SparseVector> phi = {features({{0, 1}, {1, 0.5}}), features({{1, 1}, {2, 2}}),
                                         features({{2, 1}, {3, 1}})};
  const Real delta[] = {1, -0.5, 2};
  const double expected_rupee[] = {0.7905694150420949, 0.7447734554883115, 1.9211532781204075};
  const std::vector<std::vector<double>> expected_h = {{0.5, 0.25, 0, 0}, {0.375, -0.1875, -0.75, 0}, {0.625, 0.4375, 1.625, 1.375}};
  const std::vector<std::vector<double>> expected_dbar = {
      {1, 0.5, 0, 0},  // β = 1 at the first step
      {0.3055555555555557, -0.12499999999999989, -0.5555555555555555, 0},
      {0.38524590163934436, 0.4385245901639346, 1.3114754098360657, 0.819672131147541}};
  for (int k = 0; k < 3; ++k) {
    e.decay(0.5);
    e.add(phi[k], 1);
    e.settle();
    EXPECT_NEAR(rupee.update(delta[k], phi[k], e), expected_rupee[k], 1e-12) << "step " << k;
    for (Index i = 0; i < 4; ++i) {
      EXPECT_NEAR(rupee.h_at(i), expected_h[k][i], 1e-12) << "step " << k << " h_" << i;
      EXPECT_NEAR(rupee.dbar_at(i), expected_dbar[k][i], 1e-12) << "step " << k << " dbar_" << i;
    }
  }
  EXPECT_NEAR(rupee.value(), expected_rupee[2], 1e-12);
}

TEST(Rupee, DefaultsFollowTheStepSize) {
  RupeeParams p;
  p.memory = 10;
  p.alpha = 0.03;
  Rupee rupee(p);
  EXPECT_NEAR(rupee.alpha_h(), 0.15, 1e-15);
  EXPECT_NEAR(rupee.beta0(), 0.001, 1e-15);
}

// The incremental hᵀd̄ (lazy κ scaling, O(|e| + |φ|) per step) equals the dense product.
TEST(Rupee, IncrementalProductMatchesTheDenseOne) {
  constexpr Index kMemory = 50;
  RupeeParams p;
  p.memory = kMemory;
  p.alpha = 0.3;  // β₀ = .01: κ decays, and refresh happens every 7 steps
  p.refresh_every = 7;
  Rupee rupee(p);
  LazyTrace e(kMemory, exact_trace());
  Rng rng(5);
  SparseVector phi(5);
  for (int t = 0; t < 500; ++t) {
    phi.clear();
    const Index start = static_cast<Index>(rng.below(kMemory - 5));
    for (Index k = 0; k < 5; ++k) phi.push(start + k, static_cast<Real>(rng.uniform(0, 1)));
    e.decay(0.7);
    e.add(phi, 1);
    e.settle();
    const Real value = rupee.update(static_cast<Real>(rng.normal()), phi, e);
    double dense = 0;
    for (Index i = 0; i < kMemory; ++i) dense += rupee.h_at(i) * rupee.dbar_at(i);
    ASSERT_NEAR(value, std::sqrt(std::abs(dense)), 1e-9) << "step " << t;
  }
}

TEST(Rupee, RejectsBadParameters) {
  RupeeParams p;
  p.memory = 4;
  p.alpha = -1;
  EXPECT_THAT([p] { Rupee r(p); }, ThrowsMessage<InvalidParameter>(HasSubstr("Rupee: alpha = -1: expected a finite value > 0")));
  p.alpha = 0.1;
  p.beta0 = 2;
  EXPECT_THAT([p] { Rupee r(p); }, ThrowsMessage<InvalidParameter>(HasSubstr("Rupee: beta0 = 2: expected a value in (0, 1]")));
  p.beta0.reset();
  p.memory = 0;
  EXPECT_THAT([p] { Rupee r(p); }, ThrowsMessage<InvalidParameter>(HasSubstr("Rupee: memory = 0: expected an integer >= 1")));
  p.memory = 4;
  Rupee rupee(p);
  LazyTrace wrong(5, exact_trace());
  EXPECT_THAT([&] { rupee.update(1, features({{0, 1}}), wrong); },
              ThrowsMessage<InvalidParameter>(HasSubstr("Rupee::update: trace memory = 5: expected 4")));
}

}  // namespace
}  // namespace horde
