// value_error: a demon's RMS error to the closed-form answer on an environment with known
// dynamics (the random walk), checked by hand: with zero weights the error is the RMS of the
// true values themselves (i/8 for the uniform walk over 7 states: √(140/448)); after learning,
// GTD(λ) on the shipped off-policy walk ends close to its target's values; questions the
// closed form does not cover (an action-value learner) give none.
#include "apps/horde/value_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "apps/horde/load_horde.h"
#include "tests/apps/cli_helpers.h"

namespace horde {
namespace {

class ValueError : public testing::TempFolderTest {
 protected:
  ValueError() : TempFolderTest("horde_value_error") {}
  LoadedHorde load(const std::string& yaml) {
    const std::string path = (dir_ / "c.yaml").string();
    std::ofstream(path) << yaml;
    LoadedHorde loaded = load_horde(path, {}, true);
    if (!loaded.ok()) ADD_FAILURE() << loaded.config.diagnostics.report();
    return loaded;
  }
};

const char* const kWalk =
    "environment: {type: random_walk, states: 7}\n"
    "features: {tabular: {type: one_hot, signal: state, size: 9}}\n"
    "policies:\n"
    "  uniform: {type: uniform}\n"
    "  right: {type: fixed, distribution: [0.3, 0.7]}\n"
    "demons:\n"
    "  - {name: v, learner: {type: td, alpha: 0.1}, question: {target: uniform, gamma: 1, r: reward},\n"
    "     answer: {behaviour: uniform, features: tabular, lambda: 0}}\n"
    "  - {name: v_right_z, learner: {type: gtd, alpha: 0.1, alpha_w: 0.1},\n"
    "     question: {target: right, gamma: 1, r: reward, z: 2}, answer: {behaviour: uniform, features: tabular, lambda: 0}}\n"
    "  - {name: q, learner: {type: gq, alpha: 0.1, alpha_w: 0.1}, question: {target: right, gamma: 1, r: reward},\n"
    "     answer: {behaviour: uniform, features: tabular, lambda: 0}}\n"
    "run: {steps: 10}\n";

TEST_F(ValueError, ZeroWeightsGiveTheRmsOfTheTrueValues) {
  LoadedHorde loaded = load(kWalk);
  ASSERT_TRUE(loaded.ok());
  Environment& env = *loaded.compiled.environment;
  const Horde horde(*loaded.compiled.model, env, 1);
  const auto& known = dynamic_cast<const KnownDynamics&>(env);
  // Uniform walk, reward 1 at the right end: v(i) = i/8, so RMS = √((1² + … + 7²)/(64·7)).
  EXPECT_NEAR(*value_error(horde, 0, known), std::sqrt(140.0 / 448.0), 1e-12);
  // Right with 0.7, z = 2 paid at either end: v(i) = P(right end)·1 + 2 (every episode ends).
  double squares = 0;
  const double r = 0.3 / 0.7;
  for (int i = 1; i <= 7; ++i) {
    const double v = (1 - std::pow(r, i)) / (1 - std::pow(r, 8)) + 2;
    squares += v * v;
  }
  EXPECT_NEAR(*value_error(horde, 1, known), std::sqrt(squares / 7), 1e-12);
  EXPECT_FALSE(value_error(horde, 2, known).has_value());  // gq: action values
}

TEST_F(ValueError, LearnedOffPolicyValuesAreCloseToTheClosedForm) {
  LoadedHorde loaded = load_horde(testing::config("random_walk.yaml"), {}, true);
  ASSERT_TRUE(loaded.ok());
  Environment& env = *loaded.compiled.environment;
  Horde horde(*loaded.compiled.model, env, loaded.compiled.run.seed);
  const auto& known = dynamic_cast<const KnownDynamics&>(env);
  const Index v = horde.model().find_demon("v_target");
  const double before = *value_error(horde, v, known);
  horde.start();
  while (horde.steps() < loaded.compiled.run.steps) horde.step();  // 320 000
  const double after = *value_error(horde, v, known);
  EXPECT_GT(before, 0.5);  // v_π of the 0.3/0.7 target: RMS 0.79 from zero weights
  EXPECT_LT(after, 0.02);  // measured 0.0065 after 320 000 steps (seed 1; 0.065 after 100 000)
}

}  // namespace
}  // namespace horde
