// Templates: a demon family declared once, `use:` merges it under each demon.
#include "dsl/templates.h"

#include <gtest/gtest.h>

#include "dsl/canonical_yaml.h"
#include "dsl/yaml_loader.h"

namespace horde {
namespace {

Spec expanded(const std::string& text, Diagnostics& diagnostics) {
  Spec spec = *load_yaml_text(text, "t.yaml", diagnostics);
  expand_templates(spec, diagnostics);
  return spec;
}

TEST(Templates, DemonValuesOverrideTheTemplatesTheyUse) {
  Diagnostics diagnostics;
  Spec spec = expanded(
      "templates:\n"
      "  base: {learner: {type: td, alpha: 0.1}, answer: {lambda: 0.5, features: tiles}}\n"
      "  slow: {use: base, learner: {alpha: 0.01}}\n"
      "demons:\n"
      "  - {name: a, use: base, answer: {lambda: 0.9}}\n"
      "  - {name: b, use: [slow], question: {gamma: 0.5}}\n"
      "  - {name: c}\n",
      diagnostics);
  ASSERT_FALSE(diagnostics.has_errors()) << diagnostics.report();
  EXPECT_EQ(spec.find("templates"), nullptr);
  const Spec& demons = *spec.find("demons");
  EXPECT_EQ(print_flow(demons.items()[0]),
            "{learner: {type: td, alpha: 0.1}, answer: {lambda: 0.9, features: tiles}, name: a}");
  EXPECT_EQ(print_flow(demons.items()[1]),
            "{learner: {type: td, alpha: 0.01}, answer: {lambda: 0.5, features: tiles}, name: b, question: {gamma: 0.5}}");
  EXPECT_EQ(print_flow(demons.items()[2]), "{name: c}");
  // Values keep the location of the template that set them.
  EXPECT_EQ(demons.items()[1].find("learner")->find("alpha")->location().str(), "t.yaml:3:38");
  EXPECT_EQ(demons.items()[1].find("learner")->find("type")->location().str(), "t.yaml:2:26");
}

TEST(Templates, UnknownTemplatesAndCyclesAreReported) {
  Diagnostics diagnostics;
  expanded(
      "templates:\n"
      "  base: {learner: {alpha: 0.1}}\n"
      "  loop_a: {use: loop_b}\n"
      "  loop_b: {use: loop_a}\n"
      "demons:\n"
      "  - {name: a, use: bsae}\n"
      "  - {name: b, use: loop_a}\n",
      diagnostics);
  EXPECT_EQ(diagnostics.report(),
            "t.yaml:6:20: error: demons.a.use: unknown template 'bsae'\n"
            "  note: did you mean 'base'?\n"
            "t.yaml:4:17: error: templates.loop_b.use: template cycle: loop_a -> loop_b -> loop_a\n"
            "2 errors\n");
}

}  // namespace
}  // namespace horde
