// Each question function of questions/ builds what its doc says, from plain Params: the scalar
// functions for γ, r and z, and the target policies.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "questions/question_functions.h"
#include "tests/registries/sample_signals.h"

namespace horde {
namespace {

using testing::sample_lookup;

std::vector<double> state = testing::sample_state();  // x, y, flag

double eval(const std::string& type, const Params& p) { return question_functions().at(type).build(p, sample_lookup)->evaluate(state); }

TEST(QuestionFunctions, RegisteredInOrderAndUnknownTypesListTheKnownOnes) {
  EXPECT_EQ(question_functions().names(), (std::vector<std::string>{"scaled", "sum", "product", "indicator", "clip",
                                                                     "terminate_when", "timescale"}));
  try {
    question_functions().at("scaledd");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "unknown question function type 'scaledd' (known: scaled, sum, product, indicator, clip, "
              "terminate_when, timescale)");
  }
}

TEST(QuestionFunctions, ScaledIsScaleTimesSignalPlusOffset) {
  Params scaled;
  scaled.set("signal", std::string("x"));
  scaled.set("scale", 0.5);
  scaled.set("offset", -0.01);
  EXPECT_DOUBLE_EQ(eval("scaled", scaled), 0.99);
}

TEST(QuestionFunctions, SumWeighsEachSignalAndRefusesAWeightCountThatDiffers) {
  Params sum;
  sum.set("signals", std::vector<std::string>{"x", "y"});
  EXPECT_DOUBLE_EQ(eval("sum", sum), -1.0);  // weights 1 by default
  sum.set("weights", std::vector<double>{1.0, 2.0});
  EXPECT_DOUBLE_EQ(eval("sum", sum), 2.0 - 6.0);
  sum.set("weights", std::vector<double>{1.0});
  try {
    eval("sum", sum);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "weights: 1 weights for 2 signals");
  }
}

TEST(QuestionFunctions, ProductMultipliesTheSignals) {
  Params product;
  product.set("signals", std::vector<std::string>{"x", "y", "flag"});
  EXPECT_DOUBLE_EQ(eval("product", product), -6.0);
}

TEST(QuestionFunctions, IndicatorIsInsideWithinTheBoundsInclusiveElseOutside) {
  Params in;
  in.set("signal", std::string("x"));
  in.set("min", 1.5);
  in.set("max", 2.0);
  in.set("inside", 3.0);
  in.set("outside", -1.0);
  EXPECT_DOUBLE_EQ(eval("indicator", in), 3.0);  // x = 2 = max: inside
  in.set("signal", std::string("y"));
  EXPECT_DOUBLE_EQ(eval("indicator", in), -1.0);
}

TEST(QuestionFunctions, ClipClampsTheSignal) {
  Params clip;
  clip.set("signal", std::string("x"));
  clip.set("min", -1.0);
  clip.set("max", 1.5);
  EXPECT_DOUBLE_EQ(eval("clip", clip), 1.5);
  clip.set("signal", std::string("y"));
  EXPECT_DOUBLE_EQ(eval("clip", clip), -1.0);
}

TEST(QuestionFunctions, TerminateWhenIsZeroWhileTheSignalIsInRangeElseGamma) {
  Params stop;
  stop.set("signal", std::string("flag"));
  stop.set("min", 0.5);
  stop.set("max", INFINITY);
  stop.set("gamma", 0.8);
  EXPECT_DOUBLE_EQ(eval("terminate_when", stop), 0.0);  // flag = 1: terminates
  state[2] = 0;
  EXPECT_DOUBLE_EQ(eval("terminate_when", stop), 0.8);
  state[2] = 1;
}

TEST(QuestionFunctions, TimescaleIsOneMinusOneOverSteps) {
  Params ts;
  ts.set("steps", 10.0);
  auto f = question_functions().at("timescale").build(ts, sample_lookup);
  EXPECT_DOUBLE_EQ(f->evaluate(state), 0.9);
  EXPECT_EQ(f->describe(), "timescale 10");
}

TEST(TargetPolicies, EachFillsItsKindAndParameters) {
  Params constant;
  constant.set("action", std::int64_t{2});
  PolicyDecl d = constant_action_policy().build(constant);
  EXPECT_EQ(d.kind, PolicyKind::constant_action);
  EXPECT_EQ(d.action, 2u);

  Params greedy;
  greedy.set("demon", std::string("control"));
  d = greedy_policy().build(greedy);
  EXPECT_EQ(d.kind, PolicyKind::greedy);
  EXPECT_EQ(d.demon, "control");

  Params gibbs;
  gibbs.set("demon", std::string("actor"));
  gibbs.set("temperature", 0.25);
  d = gibbs_policy().build(gibbs);
  EXPECT_EQ(d.kind, PolicyKind::gibbs);
  EXPECT_EQ(d.demon, "actor");
  EXPECT_DOUBLE_EQ(d.temperature, 0.25);
  EXPECT_EQ(constant_action_policy().type, "constant_action");
  EXPECT_EQ(greedy_policy().type, "greedy");
  EXPECT_EQ(gibbs_policy().type, "gibbs");
}

}  // namespace
}  // namespace horde
