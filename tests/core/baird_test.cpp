// Baird's counterexample (Sutton & Barto 2nd ed., §11.2, §11.7, §11.8; ALGORITHMS.md, "Checks
// with known outcomes"): off-policy semi-gradient TD(0) diverges, TDC / GTD(0) stays bounded
// and drives the projected Bellman error to 0, emphatic TD in expectation converges.
// The errors are computed exactly from the model (tests/core/baird_model.h).
#include "core/environments/baird_counterexample.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/learners/gtd_lambda.h"
#include "core/rng.h"
#include "tests/core/baird_model.h"

namespace horde {
namespace {

using namespace baird_model;

Eigen::VectorXd as_eigen(std::span<const Real> w) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(w.size()));
  for (std::size_t i = 0; i < w.size(); ++i) out(static_cast<Eigen::Index>(i)) = w[i];
  return out;
}

double max_abs(std::span<const Real> w) {
  double m = 0;
  for (Real x : w) m = std::max(m, std::abs(double(x)));
  return m;
}

TEST(BairdModel, ErrorsOfTheInitialWeights) {
  // v(0..5) = 2·1 + 1 = 3, v(6) = 10 + 2·1 = 12; δ̄(0..5) = 0.99·12 − 3 = 8.88, δ̄(6) = −0.12.
  const Eigen::VectorXd w = initial_weights();
  EXPECT_NEAR(value_error(w), (6 * 9.0 + 144) / 7, 1e-12);
  // The 7 feature vectors are independent, so Π = I here and the PBE is the Bellman error.
  EXPECT_NEAR(projected_bellman_error(w), (6 * 8.88 * 8.88 + 0.12 * 0.12) / 7, 1e-9);
}

// Runs `steps` behaviour steps (dashed 6/7, solid 1/7) through GTD(0) from w₀; the target is
// solid, so ρ = 7 after solid and 0 after dashed. Calls watch(learner) after every step.
template <class Watch>
void run_gtd0(GTDLambda& gtd, std::uint64_t seed, int steps, Watch watch) {
  const Eigen::VectorXd w0 = initial_weights();
  gtd.set_weights(std::vector<Real>(w0.data(), w0.data() + w0.size()));
  Baird baird;
  Rng behaviour = Rng::stream(seed, "behaviour");
  SparseVector phi(2), phi_next(2);
  const TimeStep* t = &baird.reset(seed);
  Baird::features(static_cast<std::size_t>(t->observation[0]), phi);
  for (int k = 0; k < steps; ++k) {
    const Index action = behaviour.bernoulli(Baird::kDashedProbability) ? Baird::kDashed : Baird::kSolid;
    const Real rho = action == Baird::kSolid ? Real(7) : Real(0);
    t = &baird.step(action);
    Baird::features(static_cast<std::size_t>(t->observation[0]), phi_next);
    const Real gamma = static_cast<Real>(t->discount);
    gtd.update(phi, phi_next, {.rho = rho, .gamma = gamma, .lambda = 0, .gamma_next = gamma, .lambda_next = 0});
    std::swap(phi, phi_next);
    watch(gtd);
  }
}

// With α_w = 0 the correction weights stay 0 and GTD(0) is off-policy semi-gradient TD(0):
// e = ρφ, v += α ρ δ φ.
TEST(Baird, OffPolicySemiGradientTdDiverges) {
  for (std::uint64_t seed : {1, 2, 3}) {
    GTDLambda td({.memory = 8, .alpha_v = 0.01, .alpha_w = 0, .trace = {}});
    run_gtd0(td, seed, 5000, [](const GTDLambda&) {});
    const double largest = max_abs(td.weights());
    RecordProperty("max_weight_at_5000_seed_" + std::to_string(seed), std::to_string(largest));
    EXPECT_GT(largest, 1e5) << "seed " << seed;  // measured: 3e6 .. 7e6
    EXPECT_GT(projected_bellman_error(as_eigen(td.weights())), 1e10) << "seed " << seed;
  }
}

TEST(Baird, TdcStaysBoundedAndDrivesTheProjectedBellmanErrorToZero) {
  for (std::uint64_t seed : {1, 2, 3}) {
    GTDLambda tdc({.memory = 8, .alpha_v = 0.005, .alpha_w = 0.05, .trace = {}});
    double largest = 0;
    run_gtd0(tdc, seed, 5000, [&](const GTDLambda& l) { largest = std::max(largest, max_abs(l.weights())); });
    const double pbe = projected_bellman_error(as_eigen(tdc.weights()));
    RecordProperty("sqrt_pbe_at_5000_seed_" + std::to_string(seed), std::to_string(std::sqrt(pbe)));
    EXPECT_LE(largest, 10.0 + 1e-9) << "seed " << seed;     // never beyond w₀'s largest entry
    EXPECT_LT(std::sqrt(pbe), 0.03) << "seed " << seed;     // from 8.22 at w₀; measured 0.002 .. 0.015
  }
}

// Semi-gradient TD in expectation (S&B figure 11.2, right): w += α Φᵀ D δ̄(w) diverges too.
// The iteration is linear, w ← (I + α Φᵀ D (γP_π − I) Φ) w, and its matrix has an eigenvalue
// outside the unit circle.
TEST(Baird, ExpectedSemiGradientTdDiverges) {
  const Eigen::MatrixXd Phi = features();
  const Eigen::MatrixXd D = behaviour_distribution().asDiagonal();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(Baird::kStates, Baird::kStates);
  const Eigen::MatrixXd iteration = Eigen::MatrixXd::Identity(8, 8) +
                                    0.01 * Phi.transpose() * D * (kGamma * target_transitions() - I) * Phi;
  const double radius = iteration.eigenvalues().cwiseAbs().maxCoeff();
  RecordProperty("spectral_radius", std::to_string(radius));
  EXPECT_GT(radius, 1.001);
  Eigen::VectorXd w = initial_weights();
  for (int sweep = 0; sweep < 1000; ++sweep) w += 0.01 * Phi.transpose() * D * bellman_error(w);
  EXPECT_GT(w.cwiseAbs().maxCoeff(), 300);  // S&B figure 11.2: a few hundred after 1000 sweeps
  for (int sweep = 0; sweep < 2000; ++sweep) w += 0.01 * Phi.transpose() * D * bellman_error(w);
  EXPECT_GT(w.cwiseAbs().maxCoeff(), 1e4);  // measured 4.5e4 after 3000 sweeps (radius 1.0024)
}

// Emphatic TD(0) in expectation (S&B §11.8, figure 11.6): with the learner's equations
// F_t = ρ_{t−1}γF_{t−1} + I_t, M_t = F_t (λ = 0), e_t = ρ_t M_t φ_t, the expected update is
// w += α Φᵀ F̄ δ̄(w), where f = d_μ(s)·E[F_t | S_t = s] solves f = d_μ∘i + γ P_πᵀ f (i = 1).
TEST(Baird, ExpectedEmphaticTdConverges) {
  const Eigen::MatrixXd Phi = features();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(Baird::kStates, Baird::kStates);
  const Eigen::VectorXd f = (I - kGamma * target_transitions().transpose()).lu().solve(behaviour_distribution());
  EXPECT_NEAR(f(0), 1.0 / 7, 1e-12);
  EXPECT_NEAR(f(6), (1 + 6 * kGamma) / (7 * (1 - kGamma)), 1e-9);  // 99.14: the lower state is emphasised
  Eigen::VectorXd w = initial_weights();
  double largest = 0;
  for (int sweep = 0; sweep < 200; ++sweep) {
    w += 0.03 * Phi.transpose() * f.asDiagonal() * bellman_error(w);
    largest = std::max(largest, w.cwiseAbs().maxCoeff());
  }
  RecordProperty("sqrt_ve_at_200", std::to_string(std::sqrt(value_error(w))));
  EXPECT_LT(largest, 10.0 + 1e-9);
  EXPECT_LT(std::sqrt(value_error(w)), 1e-4);              // from 5.32; measured 3e-5
  EXPECT_LT(std::sqrt(projected_bellman_error(w)), 1e-4);  // from 8.22; measured 5e-5
}

}  // namespace
}  // namespace horde
