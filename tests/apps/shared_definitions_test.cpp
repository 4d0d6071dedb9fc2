// Definitions that are equal under different names (two policies, two feature maps, two derived
// signals written alike) compile to one shared computation, and every one of the names works:
// before, the second name was reported unknown ("unknown policy 't' (known: 'b')").
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "apps/horde/load_horde.h"
#include "core/horde/horde.h"
#include "tests/apps/cli_helpers.h"

namespace horde {
namespace {

class SharedDefinitions : public testing::TempFolderTest {
 protected:
  SharedDefinitions() : TempFolderTest("shared_definitions") {}
};

TEST_F(SharedDefinitions, EveryNameOfAnEqualDefinitionWorks) {
  const auto file = dir_ / "c.yaml";
  std::ofstream(file) << "environment: {type: random_walk}\n"
                         "signals:\n"
                         "  double_state: {type: scaled, signal: state, scale: 2}\n"
                         "  twice_state: {type: scaled, signal: state, scale: 2}\n"
                         "features:\n"
                         "  table: {type: one_hot, signal: state, size: 7}\n"
                         "  same_table: {type: one_hot, signal: state, size: 7}\n"
                         "policies:\n"
                         "  b: {type: uniform}\n"
                         "  t: {type: uniform}\n"
                         "demons:\n"
                         "  - name: first\n"
                         "    learner: {type: td, alpha: 0.1}\n"
                         "    question: {target: b, gamma: 0.9, r: double_state}\n"
                         "    answer: {behaviour: b, features: table}\n"
                         "  - name: second\n"
                         "    learner: {type: td, alpha: 0.1}\n"
                         "    question: {target: t, gamma: 0.9, r: twice_state}\n"
                         "    answer: {behaviour: t, features: same_table}\n"
                         "run: {steps: 200}\n";
  LoadedHorde l = load_horde(file.string(), {}, true);
  ASSERT_TRUE(l.ok()) << l.config.diagnostics.report();
  const HordeModel& m = *l.compiled.model;
  EXPECT_EQ(m.feature_maps().size(), 1u);  // one computation each
  EXPECT_EQ(m.policies().size(), 1u);
  Horde h(m, *l.compiled.environment, 3);
  h.start();
  for (int t = 0; t < 200; ++t) h.step();
  EXPECT_NE(h.report(0).prediction, 0);
  EXPECT_EQ(h.report(0).prediction, h.report(1).prediction);  // the same question, twice
}

}  // namespace
}  // namespace horde
