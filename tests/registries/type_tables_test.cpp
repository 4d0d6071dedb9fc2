// The registered types build what their docs say, from plain Params.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "answers/answer_functions.h"
#include "core/horde/builders.h"
#include "questions/question_functions.h"

namespace horde {
namespace {

// Signals: 0 = x, 1 = y, 2 = flag.
Index lookup(const std::string& name) {
  if (name == "x") return 0;
  if (name == "y") return 1;
  if (name == "flag") return 2;
  throw std::invalid_argument("unknown signal '" + name + "'");
}

std::vector<double> state = {2.0, -3.0, 1.0};

double eval(const SignalFunctionTable& table, const std::string& type, const Params& p) {
  return table.at(type).build(p, lookup)->evaluate(state);
}

TEST(TypeTables, CommonSignalFunctionsComputeTheirValues) {
  Params scaled;
  scaled.set("signal", std::string("x"));
  scaled.set("scale", 0.5);
  scaled.set("offset", -0.01);
  EXPECT_DOUBLE_EQ(eval(question_functions(), "scaled", scaled), 0.99);

  Params sum;
  sum.set("signals", std::vector<std::string>{"x", "y"});
  sum.set("weights", std::vector<double>{1.0, 2.0});
  EXPECT_DOUBLE_EQ(eval(question_functions(), "sum", sum), 2.0 - 6.0);

  Params stop;
  stop.set("signal", std::string("flag"));
  stop.set("min", 0.5);
  stop.set("max", INFINITY);
  stop.set("gamma", 0.8);
  EXPECT_DOUBLE_EQ(eval(question_functions(), "terminate_when", stop), 0.0);  // flag = 1: terminates
  state[2] = 0;
  EXPECT_DOUBLE_EQ(eval(question_functions(), "terminate_when", stop), 0.8);
  state[2] = 1;

  Params ts;
  ts.set("steps", 10.0);
  EXPECT_DOUBLE_EQ(eval(answer_functions(), "timescale", ts), 0.9);
}

TEST(TypeTables, UnknownTypeListsTheKnownOnes) {
  try {
    question_functions().at("scaledd");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "unknown question function type 'scaledd' (known: scaled, sum, product, indicator, clip, "
              "terminate_when, timescale)");
  }
}

TEST(TypeTables, TileCoderEachVariableOnItsOwnByDefault) {
  Params v1, v2, p;
  for (auto* v : {&v1, &v2}) {
    v->set("min", 0.0);
    v->set("max", 10.0);
    v->set("resolution", std::int64_t{8});
    v->set("wrap", false);
  }
  v1.set("signal", std::string("x"));
  v2.set("signal", std::string("y"));
  p.set("variables", std::vector<Params>{v1, v2});
  p.set("tilings", std::int64_t{16});
  p.set("memory", std::int64_t{1000001});
  p.set("bias", true);
  p.set("joint", false);
  p.set("count_collisions", false);
  auto map = feature_map_types().at("tile_coder").build(p, lookup, 3);
  EXPECT_EQ(map->max_active(), 2u * 16 + 1);
  SparseVector phi(map->max_active());
  map->encode(state, phi);
  EXPECT_EQ(phi.size(), 33u);
  p.set("joint", true);
  EXPECT_EQ(feature_map_types().at("tile_coder").build(p, lookup, 3)->max_active(), 17u);
}

TEST(TypeTables, TableFeaturesSelectRowsAndRejectRaggedValues) {
  Params p;
  p.set("signal", std::string("flag"));
  p.set("width", std::int64_t{3});
  p.set("values", std::vector<double>{1, 0, 2, 0, 5, 0});
  auto map = feature_map_types().at("table").build(p, lookup, 3);
  SparseVector phi(map->max_active());
  map->encode(state, phi);  // flag = 1: the second row
  ASSERT_EQ(phi.size(), 1u);
  EXPECT_EQ(phi.index(0), 1u);
  EXPECT_DOUBLE_EQ(phi.value(0), 5.0);
  p.set("values", std::vector<double>{1, 0});
  EXPECT_THROW(feature_map_types().at("table").build(p, lookup, 3), std::invalid_argument);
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
