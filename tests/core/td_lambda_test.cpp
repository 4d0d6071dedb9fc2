#include "core/learners/td_lambda.h"

#include "core/check.h"
#include "learner_test_data.h"

namespace horde {
namespace {

using test::episode_features;
using test::episode_transitions;
using test::expect_near_all;
using testing::HasSubstr;
using testing::ThrowsMessage;

TDLambdaParams params(Real alpha = 0.1) {
  TDLambdaParams p;
  p.memory = 4;
  p.alpha = alpha;
  p.trace.threshold = 0;
  return p;
}

// e = γλe + Iφ, v += αδe (ρ ignored), with v0 = (0.5, -1, 2, 1) and α = 0.1.
TEST(TDLambda, ThreeHandComputedStepsWithInterestCumulantAndTermination) {
  TDLambda td(params());
  const std::vector<Real> v0 = {0.5, -1, 2, 1};
  td.set_weights(v0);
  const auto phi = episode_features();
  const auto t = episode_transitions();
  // δ0 = 0.3 + 0.1·5 + 0.9·(v·φ1 = 3) − (v·φ0 = 0) = 3.5; e0 = 0.8φ0.
  EXPECT_NEAR(td.update(phi[0], phi[1], t[0]), 3.5, 1e-12);
  expect_near_all(test::dense_trace(td.trace(), 4), {0.8, 0.4, 0, 0});
  expect_near_all(td.weights(), {0.78, -0.86, 2.0, 1.0});
  EXPECT_NEAR(td.update(phi[1], phi[2], t[1]), -0.74, 1e-12);
  expect_near_all(test::dense_trace(td.trace(), 4), {0.432, 1.216, 2.0, 0});
  expect_near_all(td.weights(), {0.748032, -0.949984, 1.852, 1.0});
  // Termination: δ2 = 1 + 1·2 + 0 − v·φ2.
  EXPECT_NEAR(td.update(phi[2], phi[3], t[2]), 0.148, 1e-12);
  expect_near_all(test::dense_trace(td.trace(), 4), {0.1728, 0.4864, 1.3, 0.5});
  expect_near_all(td.weights(), {0.75058944, -0.94278528, 1.87124, 1.0074});
  EXPECT_NEAR(td.predict(phi[2]), 1.87124 + 1.0074, 1e-12);
  td.start_episode();
  EXPECT_EQ(td.trace().size(), 0u);
}

TEST(TDLambda, RejectsBadParameters) {
  auto with = [](auto change) {
    TDLambdaParams p = params();
    change(p);
    return [p] { TDLambda td(p); };
  };
  EXPECT_THAT(with([](TDLambdaParams& p) { p.alpha = -0.1; }),
              ThrowsMessage<InvalidParameter>(HasSubstr("TDLambda: alpha = -0.1: expected a finite value > 0")));
  EXPECT_THAT(with([](TDLambdaParams& p) { p.memory = 0; }),
              ThrowsMessage<InvalidParameter>(HasSubstr("TDLambda: memory = 0: expected an integer >= 1")));
  EXPECT_THAT(with([](TDLambdaParams& p) { p.trace.cap = 0; }),
              ThrowsMessage<InvalidParameter>(HasSubstr("TDLambda trace: cap = 0")));
}

TEST(TDLambda, RejectsOutOfDomainStepScalarsAndIndices) {
  TDLambda td(params());
  const auto phi = episode_features();
  Transition t;
  t.gamma = 1.5;
  EXPECT_THAT([&] { td.update(phi[0], phi[1], t); },
              ThrowsMessage<InvalidParameter>(HasSubstr("TDLambda::update: gamma = 1.5: expected a value in [0, 1]")));
  t = Transition{};
  t.lambda_next = -0.1;
  EXPECT_THAT([&] { td.update(phi[0], phi[1], t); },
              ThrowsMessage<InvalidParameter>(HasSubstr("TDLambda::update: lambda_next = -0.1")));
  EXPECT_THAT([&] { td.update(test::features({{4, 1}}), phi[1], Transition{}); },
              ThrowsMessage<std::out_of_range>(HasSubstr("TDLambda::update: phi has index 4 >= memory 4")));
  EXPECT_THAT([&] { td.set_weights(std::vector<Real>(3)); },
              ThrowsMessage<InvalidParameter>(HasSubstr("TDLambda::set_weights: weights size = 3: expected 4")));
}

}  // namespace
}  // namespace horde
