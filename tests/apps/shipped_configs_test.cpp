// The shipped example configs learn what their comments promise, checked against closed
// forms: each config is loaded and compiled exactly as `horde run` does (load_horde), run for
// its configured steps, and the demons' weights are compared with the known answers.
// (configs/examples/mountain_car.yaml and nexting.lua are run end to end by horde_cli_test.)
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>

#include "apps/horde/load_horde.h"
#include "core/horde/horde.h"
#include "tests/apps/cli_helpers.h"
#include "tests/core/baird_model.h"

namespace horde {
namespace {

using testing::config;

// A compiled shipped config and its Horde, run for the config's `run.steps`.
struct ShippedRun {
  LoadedHorde loaded;
  std::unique_ptr<Horde> horde;

  explicit ShippedRun(const std::string& name) : loaded(load_horde(config(name), {}, true)) {
    if (!loaded.ok() || !loaded.compiled.ok()) throw std::runtime_error(loaded.config.diagnostics.report());
    const RunSettings& run = loaded.compiled.run;
    horde = std::make_unique<Horde>(*loaded.compiled.model, *loaded.compiled.environment, run.seed, run.threads);
    horde->start();
    while (horde->steps() < run.steps) horde->step();
  }
  Index demon(const std::string& name) const {
    const Index d = horde->model().find_demon(name);
    if (d == kNone) throw std::runtime_error("no demon " + name);
    return d;
  }
  double weight(const std::string& name, std::size_t i) const { return horde->weight(demon(name), i); }
};

// P(reaching the right end before the left) from state i of a walk over 0..n that steps right
// with probability p (gambler's ruin): the value of every state when the right end pays 1.
double ruin(std::size_t i, std::size_t n, double p) {
  if (i == 0) return 0;
  if (i >= n) return 1;
  if (p == 0.5) return double(i) / double(n);
  const double r = (1 - p) / p;
  return (1 - std::pow(r, double(i))) / (1 - std::pow(r, double(n)));
}

TEST(ShippedConfigs, RandomWalkLearnsTheTargetsValuesOffPolicy) {
  const ShippedRun run("random_walk.yaml");  // 7 states, tabular one-hot over 0..8, 320 000 steps
  constexpr std::size_t kEnd = 8;
  constexpr Index kLeft = 0, kRight = 1, kActions = 2;
  for (std::size_t s = 1; s < kEnd; ++s) {
    // GTD(λ) from the behaviour's data learns v_π of the target (left 0.3, right 0.7).
    EXPECT_NEAR(run.weight("v_target", s), ruin(s, kEnd, 0.7), 0.05) << "state " << s;
    // GQ(λ) learns q_π: the value of the state each action leads to.
    EXPECT_NEAR(run.weight("q_target", s * kActions + kLeft), ruin(s - 1, kEnd, 0.7), 0.05) << "state " << s;
    EXPECT_NEAR(run.weight("q_target", s * kActions + kRight), ruin(s + 1, kEnd, 0.7), 0.05) << "state " << s;
    // On-policy TD(λ) learns the behaviour's own values, i/8.
    EXPECT_NEAR(run.weight("v_behaviour", s), ruin(s, kEnd, 0.5), 0.05) << "state " << s;
  }
  // The two off-policy answers differ from the on-policy one by far more than the tolerance.
  EXPECT_GT(run.weight("v_target", 4) - run.weight("v_behaviour", 4), 0.2);
}

Eigen::VectorXd weights_of(const ShippedRun& run, const std::string& demon) {
  Eigen::VectorXd w(8);
  for (Eigen::Index i = 0; i < 8; ++i) w(i) = run.weight(demon, static_cast<std::size_t>(i));
  return w;
}

TEST(ShippedConfigs, BairdSemiGradientTdDivergesWhileTdcConverges) {
  const ShippedRun run("baird.yaml");  // 5000 steps from w₀ = (1,1,1,1,1,1,10,1)
  const Eigen::VectorXd td = weights_of(run, "semi_gradient_td"), tdc = weights_of(run, "tdc");
  const double pbe_at_start = baird_model::projected_bellman_error(baird_model::initial_weights());
  EXPECT_NEAR(std::sqrt(pbe_at_start), 8.22, 0.01);
  EXPECT_GT(td.cwiseAbs().maxCoeff(), 1e5);  // measured 1.2e7 (seed 1)
  EXPECT_GT(baird_model::projected_bellman_error(td), 1e10);
  EXPECT_LE(tdc.cwiseAbs().maxCoeff(), 10.0 + 1e-6);  // bounded by w₀'s largest entry
  EXPECT_LT(std::sqrt(baird_model::projected_bellman_error(tdc)), 0.03);
}

TEST(ShippedConfigs, InitialWeightsOfTheWrongLengthAreAConfigError) {
  const LoadedHorde loaded =
      load_horde(config("baird.yaml"), {"demons.tdc.learner.initial_weights=[1, 2, 3]"}, true);
  ASSERT_FALSE(loaded.ok());
  const std::string report = loaded.config.diagnostics.report();
  EXPECT_NE(report.find("override #1 `demons.tdc.learner.initial_weights=[1, 2, 3]`: error:"), std::string::npos)
      << report;
  EXPECT_NE(report.find("initial_weights"), std::string::npos) << report;
  EXPECT_NE(report.find("has 3 values: expected 8 (one per feature of 'baird')"), std::string::npos) << report;
}

TEST(ShippedConfigs, PoliciesWithTheWrongNumberOfActionsAreConfigErrors) {
  // Baird's environment has two actions (dashed, solid).
  const LoadedHorde loaded = load_horde(
      config("baird.yaml"), {"policies.behaviour.distribution=[0.5, 0.25, 0.25]", "policies.solid.action=2"}, true);
  ASSERT_FALSE(loaded.ok());
  const std::string report = loaded.config.diagnostics.report();
  EXPECT_NE(report.find("override #1 `policies.behaviour.distribution=[0.5, 0.25, 0.25]`: error: "
                        "policies.behaviour.distribution: has 3 probabilities: expected 2 (one per action)"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("override #2 `policies.solid.action=2`: error: policies.solid.action: action 2: expected "
                        "one of 0..1"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("2 errors"), std::string::npos) << report;
}

}  // namespace
}  // namespace horde
