// Every bad input gets a clear error: FILE:LINE:COL: error: KEY.PATH: MESSAGE, all of them.
#include <gtest/gtest.h>

#include "dsl/load_config.h"
#include "tests/dsl/fake_registries.h"

namespace horde {
namespace {

// A one-demon config whose learner, question and answer are given (flow maps on lines
// 8, 9 and 10); `extra` starts at line 11.
std::string config(const std::string& learner, const std::string& question, const std::string& answer,
                   const std::string& extra = "") {
  return "environment: {type: random_walk}\n"
         "features:\n"
         "  tiles: {type: tile_coder, tilings: 4}\n"
         "policies:\n"
         "  random: {type: uniform}\n"
         "demons:\n"
         "  - name: pred\n"
         "    learner: " + learner + "\n"
         "    question: " + question + "\n"
         "    answer: " + answer + "\n" + extra;
}

const std::string kLearner = "{type: td, alpha: 0.1}";
const std::string kQuestion = "{target: random, gamma: 0.9, r: x}";
const std::string kAnswer = "{behaviour: random, features: tiles, lambda: 0.8}";

std::string report(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return load_config_text(text, "c.yaml", overrides, testing::fake_options()).diagnostics.report();
}

TEST(Validation, AValidConfigHasNoErrors) { EXPECT_EQ(report(config(kLearner, kQuestion, kAnswer)), ""); }

TEST(Validation, UnknownKeySuggestsTheClosestKey) {
  EXPECT_EQ(report(config(kLearner, kQuestion, "{behaviour: random, features: tiles, lamda: 0.8}")),
            "c.yaml:10:50: error: demons.pred.answer.lamda: unknown key 'lamda'\n"
            "  note: did you mean 'lambda'?\n"
            "1 error\n");
}

TEST(Validation, WrongTypeNamesWhatWasExpected) {
  EXPECT_EQ(report(config(kLearner, kQuestion, kAnswer, "run: {steps: ten}\n")),
            "c.yaml:11:14: error: run.steps: expected an integer, got a string ('ten')\n1 error\n");
}

TEST(Validation, GammaLambdaAndInterestMustBeInTheUnitInterval) {
  EXPECT_EQ(report(config(kLearner, "{target: random, gamma: 1.5, r: x}", kAnswer)),
            "c.yaml:9:39: error: demons.pred.question.gamma: 1.5 is out of range: expected a number in [0, 1]\n"
            "1 error\n");
  EXPECT_EQ(report(config(kLearner, kQuestion, "{behaviour: random, features: tiles, lambda: -0.1}")),
            "c.yaml:10:58: error: demons.pred.answer.lambda: -0.1 is out of range: expected a number in [0, 1]\n"
            "1 error\n");
  EXPECT_EQ(report(config(kLearner, kQuestion, "{behaviour: random, features: tiles, interest: 2}")),
            "c.yaml:10:60: error: demons.pred.answer.interest: 2 is out of range: expected a number in [0, 1]\n"
            "1 error\n");
}

TEST(Validation, StepSizeMustBePositive) {
  EXPECT_EQ(report(config("{type: td, alpha: 0}", kQuestion, kAnswer)),
            "c.yaml:8:32: error: demons.pred.learner.alpha: 0 is out of range: expected a number > 0\n1 error\n");
  EXPECT_EQ(report(config("{type: td, alpha: -0.5}", kQuestion, kAnswer)),
            "c.yaml:8:32: error: demons.pred.learner.alpha: -0.5 is out of range: expected a number > 0\n1 error\n");
}

TEST(Validation, UnknownTypesAreCheckedInTheRegistries) {
  EXPECT_EQ(report(config(kLearner, "{target: random, gamma: {type: terminat_when, signal: goal}, r: x}", kAnswer)),
            "c.yaml:9:46: error: demons.pred.question.gamma.type: unknown continuation type 'terminat_when'\n"
            "  note: did you mean 'terminate_when'?\n"
            "1 error\n");
  EXPECT_EQ(report(config("{type: tdd, alpha: 0.1}", kQuestion, kAnswer)),
            "c.yaml:8:21: error: demons.pred.learner.type: unknown learner type 'tdd'\n"
            "  note: did you mean 'td'?\n"
            "1 error\n");
  EXPECT_EQ(report(config(kLearner, "{target: random, gamma: {type: terminate_when, signal: gaol}, r: x}", kAnswer)),
            "c.yaml:9:70: error: demons.pred.question.gamma.signal: unknown signal 'gaol'\n"
            "  note: did you mean 'goal'?\n"
            "1 error\n");
}

TEST(Validation, UnknownNamesOfSignalsPoliciesAndFeatures) {
  EXPECT_EQ(report(config(kLearner, "{target: random, gamma: 0.9, r: bal_dx}", kAnswer)),
            "c.yaml:9:47: error: demons.pred.question.r: unknown signal 'bal_dx'\n"
            "  note: did you mean 'ball_dx'?\n"
            "1 error\n");
  EXPECT_EQ(report(config(kLearner, "{target: randm, gamma: 0.9, r: x}", "{behaviour: random, features: tils}")),
            "c.yaml:9:24: error: demons.pred.question.target: unknown policy 'randm'\n"
            "  note: did you mean 'random'?\n"
            "c.yaml:10:43: error: demons.pred.answer.features: unknown feature 'tils'\n"
            "  note: did you mean 'tiles'?\n"
            "2 errors\n");
}

TEST(Validation, SignalNamesAreNotCheckedWhenTheEnvironmentsAreUnknown) {
  LoadOptions options = testing::fake_options();
  options.registries.environment_signals = nullptr;
  EXPECT_TRUE(load_config_text(config(kLearner, "{target: random, gamma: 0.9, r: anything}", kAnswer), "c.yaml", {},
                               options)
                  .ok());
}

TEST(Validation, DuplicateDemonNames) {
  EXPECT_EQ(report(config(kLearner, kQuestion, kAnswer,
                          "  - name: pred\n"
                          "    learner: {type: td, alpha: 0.1}\n"
                          "    question: {target: random, gamma: 0.9, r: x}\n"
                          "    answer: {behaviour: random, features: tiles}\n")),
            "c.yaml:11:11: error: demons[1].name: duplicate demon name 'pred'\n"
            "  note: first declared at c.yaml:7:11\n"
            "1 error\n");
}

TEST(Validation, MissingKeysAndEmptyConfigs) {
  EXPECT_EQ(report("environment: {type: random_walk}\ndemons:\n  - name: pred\n    learner: {type: td, alpha: 1}\n"),
            "c.yaml:3:5: error: demons.pred: missing required key 'question'\n"
            "c.yaml:3:5: error: demons.pred: missing required key 'answer'\n"
            "2 errors\n");
  EXPECT_EQ(report(""),
            "c.yaml:1:1: error: missing required key 'environment'\n"
            "1 error\n");  // no demons is a compile error, unless the environment plays without them
  EXPECT_EQ(report(config(kLearner, kQuestion, kAnswer, "run: {steps: 0}\n")),
            "c.yaml:11:6: error: run: steps and episodes are both 0: the run would never stop\n1 error\n");
}

TEST(Validation, AllErrorsAreReportedNotJustTheFirst) {
  EXPECT_EQ(report(config("{type: td, alpha: 0}", "{target: random, gamma: 1.5, r: x}",
                          "{behaviour: random, features: tiles, lamda: 0.8}", "run: {steps: ten, threads: 0}\n")),
            "c.yaml:8:32: error: demons.pred.learner.alpha: 0 is out of range: expected a number > 0\n"
            "c.yaml:9:39: error: demons.pred.question.gamma: 1.5 is out of range: expected a number in [0, 1]\n"
            "c.yaml:10:50: error: demons.pred.answer.lamda: unknown key 'lamda'\n"
            "  note: did you mean 'lambda'?\n"
            "c.yaml:11:14: error: run.steps: expected an integer, got a string ('ten')\n"
            "c.yaml:11:28: error: run.threads: 0 is out of range: expected an integer >= 1\n"
            "5 errors\n");
}

TEST(Validation, OverriddenValuesAreReportedAtTheOverride) {
  EXPECT_EQ(report(config(kLearner, kQuestion, kAnswer), {"demons.pred.answer.lambda=1.4", "run.sed=2"}),
            "override #2 `run.sed=2`: error: run: no such key to set (write '+run.sed=...' to add it)\n"
            "override #1 `demons.pred.answer.lambda=1.4`: error: demons.pred.answer.lambda: 1.4 is out of range: "
            "expected a number in [0, 1]\n"
            "2 errors\n");
}

TEST(Validation, InlineLuaErrorsAreReportedAtTheYamlPosition) {
  const std::string base = config(kLearner, kQuestion, kAnswer, "signals:\n");
  EXPECT_EQ(report(base + "  progress: {lua: \"function(s) return s.ball_dx - end\"}\n"),
            "c.yaml:12:19: error: signals.progress.lua: Lua syntax error: unexpected symbol near 'end'\n1 error\n");
  EXPECT_EQ(report(base + "  progress: {lua: \"42\"}\n"),
            "c.yaml:12:19: error: signals.progress.lua: expected a Lua function expression such as "
            "'function(s) return s.x end', got number\n1 error\n");
  EXPECT_EQ(report(base + "  progress: {lua: \"nil + 1\"}\n"),
            "c.yaml:12:19: error: signals.progress.lua: Lua error: attempt to perform arithmetic on a nil value\n"
            "1 error\n");
  EXPECT_EQ(report(base + "  progress:\n    lua: |\n      function(s)\n        return s.x +\n      end\n"),
            "c.yaml:14:7: error: signals.progress.lua: Lua syntax error: unexpected symbol near 'end' (line 16)\n"
            "1 error\n");
  EXPECT_EQ(report(base + "  progress: {lua: \"function(s) return 1 end\", extra: 1}\n"),
            "c.yaml:12:47: error: signals.progress.extra: unknown key 'extra' in a Lua function\n1 error\n");
}

TEST(Validation, ErrorsInsideIncludedFilesSayWhereTheyWereIncluded) {
  LoadedConfig loaded = load_config("tests/dsl/data/included_with_error.yaml", {}, testing::fake_options());
  EXPECT_EQ(loaded.diagnostics.report(),
            "tests/dsl/data/bad_base.yaml:3:3: error: environment.statez: unknown key 'statez' for environment type "
            "'random_walk'\n"
            "  note: did you mean 'states'?\n"
            "  note: included from tests/dsl/data/included_with_error.yaml:1:10\n"
            "1 error\n");
}

TEST(Validation, LuaConfigErrorsCarryTheLuaLine) {
  LoadedConfig loaded = load_config("tests/dsl/data/tagged.lua", {}, testing::fake_options());
  EXPECT_EQ(loaded.diagnostics.report(),
            "tests/dsl/data/tagged.lua:3: error: demons.far.question.gamma: 1.5 is out of range: expected a number in "
            "[0, 1]\n"
            "tests/dsl/data/tagged.lua:18: error: demons.inline.learner.alpha: -1 is out of range: expected a number > 0\n"
            "2 errors\n");
}

}  // namespace
}  // namespace horde
