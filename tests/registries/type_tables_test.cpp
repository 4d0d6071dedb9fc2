// The type tables that are no single room's: the joined tables, the learners, the environments.
#include <gtest/gtest.h>

#include <vector>

#include "answers/answer_functions.h"
#include "core/horde/builders.h"
#include "dsl/standard_registries.h"
#include "questions/question_functions.h"

namespace horde {
namespace {

// The tables that join the rooms (dsl/standard_registries.cpp): I and λ accept the
// question functions, and one policy table holds the targets and the behaviours, in the order
// `horde list` prints them.
TEST(TypeTables, JoinedTablesHoldBothRoomsInOrder) {
  EXPECT_EQ(answer_functions().what(), "answer function");
  EXPECT_EQ(answer_functions().names(), question_functions().names());
  Params ts;
  ts.set("steps", 10.0);
  const std::vector<double> state = {0.0};
  EXPECT_DOUBLE_EQ(answer_functions().at("timescale").build(ts, nullptr)->evaluate(state), 0.9);
  EXPECT_EQ(policy_types().names(), (std::vector<std::string>{"uniform", "fixed", "constant_action", "greedy",
                                                               "epsilon_greedy", "gibbs", "perturbed_gibbs"}));
  EXPECT_EQ(feature_map_types().names(), (std::vector<std::string>{"tile_coder", "dense", "one_hot", "table"}));
}

TEST(TypeTables, LearnerFillsTheDemon) {
  Params p;
  p.set("alpha", 0.1);
  p.set("alpha_w", 0.001);
  p.set("per_feature", true);
  p.set("trace_cap", std::int64_t{2000});
  p.set("trace_threshold", 1e-8);
  p.set("trace_kind", std::string("replacing"));
  DemonDecl d;
  learner_types().at("greedy_gq").build(p, d);
  EXPECT_EQ(d.learner, LearnerKind::greedy_gq);
  EXPECT_DOUBLE_EQ(d.alpha, 0.1);
  EXPECT_TRUE(d.step_sizes_per_feature);
  EXPECT_EQ(d.trace.kind, TraceKind::replacing);
}

TEST(TypeTables, PoliciesAndEnvironmentsAreRegistered) {
  Params p;
  p.set("demon", std::string("role"));
  p.set("epsilon", 0.05);
  const PolicyDecl d = policy_types().at("epsilon_greedy").build(p);
  EXPECT_EQ(d.kind, PolicyKind::epsilon_greedy);
  EXPECT_EQ(d.demon, "role");
  Params mc;
  mc.set("step_limit", std::int64_t{500});
  auto env = environment_types().at("mountain_car").build(mc);
  EXPECT_EQ(env->num_actions(), 3u);
  EXPECT_EQ(env->step_limit(), 500u);
}

// The external environment declares the signals and actions its params list; it has no
// dynamics of its own, and a half-given range is refused by name.
TEST(TypeTables, ExternalEnvironmentDeclaresItsSignalsAndRanges) {
  Params x, v, p;
  x.set("name", std::string("x"));
  x.set("min", -2.0);
  x.set("max", 2.0);
  v.set("name", std::string("v"));
  p.set("signals", std::vector<Params>{x, v});
  p.set("actions", std::int64_t{3});
  auto env = environment_types().at("external").build(p);
  EXPECT_EQ(env->signals().names(), (std::vector<std::string>{"x", "v"}));
  ASSERT_TRUE(env->signals().range(0).has_value());
  EXPECT_EQ(env->signals().range(0)->min, -2.0);
  EXPECT_EQ(env->signals().range(0)->max, 2.0);
  EXPECT_FALSE(env->signals().range(1).has_value());
  EXPECT_EQ(env->num_actions(), 3u);
  EXPECT_TRUE(env->driven_from_outside());
  EXPECT_THROW(env->reset(1), std::logic_error);

  v.set("min", 0.5);
  p.set("signals", std::vector<Params>{x, v});
  try {
    environment_types().at("external").build(p);
    FAIL() << "a range without max was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "signals: 'v': give both min and max, or neither");
  }
  v.set("max", 0.5);
  p.set("signals", std::vector<Params>{x, v});
  EXPECT_THROW(environment_types().at("external").build(p), std::invalid_argument);  // min == max
}

}  // namespace
}  // namespace horde
