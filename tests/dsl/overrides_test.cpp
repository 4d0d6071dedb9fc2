// Hydra-style overrides: =, +, ++, ~, indices, demon names, errors with did-you-mean.
#include "dsl/overrides.h"

#include <gtest/gtest.h>

#include "dsl/canonical_yaml.h"
#include "dsl/load_config.h"
#include "dsl/yaml_loader.h"

namespace horde {
namespace {

Spec sample() {
  Diagnostics diagnostics;
  return *load_yaml_text(
      "run: {seed: 1, steps: 10}\n"
      "demons:\n"
      "  - {name: pred, answer: {lambda: 0.5}}\n"
      "  - {name: role, answer: {lambda: 0.8}, use: fam}\n"
      "templates:\n"
      "  fam: {learner: {alpha: 0.1}}\n",
      "s.yaml", diagnostics);
}

// Applies overrides to the sample; returns the report.
std::string apply(Spec& spec, const std::vector<std::string>& overrides) {
  Diagnostics diagnostics;
  apply_overrides(spec, overrides, diagnostics);
  return diagnostics.report();
}

TEST(Overrides, SetAddDeleteByKeyIndexAndName) {
  Spec spec = sample();
  EXPECT_EQ(apply(spec, {"run.seed=3", "+run.threads=4", "~run.steps", "demons[0].answer.lambda=0.25",
                         "demons.role.answer.lambda=0.4", "++run.episodes=2", "++run.seed=5"}),
            "");
  EXPECT_EQ(spec.at(*KeyPath::parse("run.seed", nullptr))->as_int(), 5);
  EXPECT_EQ(spec.find("run")->find("threads")->as_int(), 4);
  EXPECT_EQ(spec.find("run")->find("steps"), nullptr);
  EXPECT_EQ(spec.find("run")->find("episodes")->as_int(), 2);
  EXPECT_DOUBLE_EQ(spec.find("demons")->items()[0].find("answer")->find("lambda")->as_number(), 0.25);
  const Spec& lambda = *spec.find("demons")->items()[1].find("answer")->find("lambda");
  EXPECT_DOUBLE_EQ(lambda.as_number(), 0.4);
  EXPECT_EQ(lambda.location().str(), "override #5 `demons.role.answer.lambda=0.4`");
  EXPECT_EQ(spec.find("run")->find("threads")->location().str(), "override #2 `+run.threads=4`");
}

TEST(Overrides, ValuesAreYaml) {
  Spec spec = sample();
  EXPECT_EQ(apply(spec, {"+run.list=[1, 2]", "+run.map={a: 1, b: [x]}", "+run.text=hello world", "+run.empty="}), "");
  EXPECT_EQ(print_flow(*spec.find("run")->find("list")), "[1, 2]");
  EXPECT_EQ(print_flow(*spec.find("run")->find("map")), "{a: 1, b: [x]}");
  EXPECT_EQ(spec.find("run")->find("text")->as_string(), "hello world");
  EXPECT_EQ(spec.find("run")->find("empty")->as_string(), "");
}

TEST(Overrides, AddAndDeleteWholeDemonsByName) {
  Spec spec = sample();
  EXPECT_EQ(apply(spec, {"+demons.extra={answer: {lambda: 0.1}}", "~demons.pred"}), "");
  const Spec& demons = *spec.find("demons");
  ASSERT_EQ(demons.items().size(), 2u);
  EXPECT_EQ(*demons.items()[0].element_name(), "role");
  EXPECT_EQ(*demons.items()[1].element_name(), "extra");
}

TEST(Overrides, TemplateValuesCanBeSetOnTheDemonOrTheFamily) {
  Spec spec = sample();
  // alpha is not written in the demon, it comes from template fam: still "existing".
  EXPECT_EQ(apply(spec, {"demons.role.learner.alpha=0.2", "templates.fam.learner.alpha=0.3"}), "");
  EXPECT_DOUBLE_EQ(spec.find("demons")->items()[1].find("learner")->find("alpha")->as_number(), 0.2);
  EXPECT_DOUBLE_EQ(spec.find("templates")->find("fam")->find("learner")->find("alpha")->as_number(), 0.3);
  // pred does not use fam: its learner.alpha does not exist.
  EXPECT_EQ(apply(spec, {"demons.pred.learner.alpha=0.2"}),
            "override #1 `demons.pred.learner.alpha=0.2`: error: demons.pred.learner: no such key to set "
            "(write '+demons.pred.learner.alpha=...' to add it)\n1 error\n");
}

TEST(Overrides, BadPathsSayWhatExists) {
  Spec spec = sample();
  EXPECT_EQ(apply(spec, {"run.sed=3", "demons.rol.answer.lambda=0.4", "+run.seed=2", "~run.nope", "demons[5].x=1",
                         "run.seed.x=1", "demons.pred.answer.lamda=0.3"}),
            "override #1 `run.sed=3`: error: run.sed: no such key to set (write '+run.sed=...' to add it)\n"
            "  note: did you mean 'seed'?\n"
            "override #2 `demons.rol.answer.lambda=0.4`: error: demons.rol: no element named 'rol' in demons\n"
            "  note: did you mean 'role'?\n"
            "override #3 `+run.seed=2`: error: run.seed: already set (write 'run.seed=...' to change it)\n"
            "override #4 `~run.nope`: error: run.nope: no such key to delete\n"
            "override #5 `demons[5].x=1`: error: demons[5]: index 5 is out of range (demons has 2 elements)\n"
            "override #6 `run.seed.x=1`: error: run.seed: is an integer (1), not a map\n"
            "override #7 `demons.pred.answer.lamda=0.3`: error: demons.pred.answer.lamda: no such key to set "
            "(write '+demons.pred.answer.lamda=...' to add it)\n"
            "  note: did you mean 'lambda'?\n"
            "7 errors\n");
}

// A level written as part of a name (templates.fam_learner for templates.fam.learner) is found
// among the deeper keys of where the path stopped.
TEST(Overrides, AMissedLevelIsSuggestedAsTheDeeperKey) {
  Spec spec = sample();
  EXPECT_EQ(apply(spec, {"templates.fam_learner.alpha=0.2", "templates.fam.learner_alpha=0.2"}),
            "override #1 `templates.fam_learner.alpha=0.2`: error: templates.fam_learner: no such key to set "
            "(write '+templates.fam_learner.alpha=...' to add it)\n"
            "  note: did you mean 'templates.fam.learner.alpha'?\n"
            "override #2 `templates.fam.learner_alpha=0.2`: error: templates.fam.learner_alpha: no such key to set "
            "(write '+templates.fam.learner_alpha=...' to add it)\n"
            "  note: did you mean 'templates.fam.learner.alpha'?\n"
            "2 errors\n");
}

TEST(Overrides, MalformedOverridesAreReported) {
  Spec spec = sample();
  EXPECT_EQ(apply(spec, {"run.seed", "~run.seed=1", "a..b=1", "x=[1,"}),
            "override #1 `run.seed`: error: expected key=value, +key=value, ++key=value or ~key\n"
            "override #2 `~run.seed=1`: error: expected key=value, +key=value, ++key=value or ~key\n"
            "override #3 `a..b=1`: error: empty key in key path 'a..b'\n"
            "override #4 `x=[1,`: error: cannot parse the value '[1,': end of sequence flow not found\n"
            "4 errors\n");
}

}  // namespace
}  // namespace horde
