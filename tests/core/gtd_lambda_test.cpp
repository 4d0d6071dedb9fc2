#include "core/learners/gtd_lambda.h"

#include "core/check.h"
#include "learner_test_data.h"

namespace horde {
namespace {

using test::episode_features;
using test::episode_transitions;
using test::expect_near_all;
using testing::HasSubstr;
using testing::ThrowsMessage;

GTDLambdaParams params() {
  GTDLambdaParams p;
  p.memory = 4;
  p.alpha_v = 0.1;
  p.alpha_w = 0.05;
  p.trace.threshold = 0;
  return p;
}

// e = ρ(Iφ + γλe), v += α_v(δe − γ'(1−λ')(eᵀw)φ'), w += α_w(δe − (wᵀφ)φ);
// v0 = (0.5, -1, 2, 1), w0 = 0, α_v = 0.1, α_w = 0.05.
TEST(GTDLambda, ThreeHandComputedStepsWithRhoInterestCumulantAndTermination) {
  GTDLambda gtd(params());
  gtd.set_weights(std::vector<Real>{0.5, -1, 2, 1});
  const auto phi = episode_features();
  const auto t = episode_transitions();
  // Step 0: δ = 3.5, e = 1.5·0.8·φ0; w = 0 so no correction yet.
  EXPECT_NEAR(gtd.update(phi[0], phi[1], t[0]), 3.5, 1e-12);
  expect_near_all(test::dense_trace(gtd.trace(), 4), {1.2, 0.6, 0, 0});
  expect_near_all(gtd.weights(), {0.92, -0.79, 2.0, 1.0});
  expect_near_all(gtd.correction_weights(), {0.21, 0.105, 0, 0});
  // Step 1: both corrections are active (eᵀw ≠ 0, wᵀφ1 ≠ 0, γ' = 0.8, λ' = 0.5).
  EXPECT_NEAR(gtd.update(phi[1], phi[2], t[1]), -0.81, 1e-12);
  expect_near_all(test::dense_trace(gtd.trace(), 4), {0.324, 0.662, 1.0, 0});
  expect_near_all(gtd.weights(), {0.893756, -0.843622, 1.913498, 0.994498});
  expect_near_all(gtd.correction_weights(), {0.196878, 0.072939, -0.051, 0});
  // Step 2 terminates: δ = r + z − vᵀφ2, no bootstrap and no v correction.
  EXPECT_NEAR(gtd.update(phi[2], phi[3], t[2]), 0.092004, 1e-12);
  expect_near_all(test::dense_trace(gtd.trace(), 4), {0.2592, 0.5296, 1.8, 1.0});
  expect_near_all(gtd.weights(), {0.89614074368, -0.83874946816, 1.93005872, 1.0036984});
  expect_near_all(gtd.correction_weights(), {0.19807037184, 0.07537526592, -0.04016964, 0.0071502});
  gtd.start_episode();
  EXPECT_EQ(gtd.trace().size(), 0u);
}

TEST(GTDLambda, ZeroRhoCutsTheTrace) {
  GTDLambda gtd(params());
  const auto phi = episode_features();
  gtd.update(phi[0], phi[1], test::make_transition(1, 1, 1, 1, 0, 0, 1, 1));
  EXPECT_EQ(gtd.trace().size(), 2u);
  gtd.update(phi[1], phi[2], test::make_transition(0, 1, 1, 1, 0, 0, 1, 1));
  EXPECT_EQ(gtd.trace().size(), 0u);  // e = 0·(Iφ + γλe)
}

TEST(GTDLambda, RejectsBadParameters) {
  auto with = [](auto change) {
    GTDLambdaParams p = params();
    change(p);
    return [p] { GTDLambda gtd(p); };
  };
  EXPECT_THAT(with([](GTDLambdaParams& p) { p.alpha_v = -1; }),
              ThrowsMessage<InvalidParameter>(HasSubstr("GTDLambda: alpha_v = -1: expected a finite value > 0")));
  EXPECT_THAT(with([](GTDLambdaParams& p) { p.alpha_w = -0.5; }),
              ThrowsMessage<InvalidParameter>(HasSubstr("GTDLambda: alpha_w = -0.5: expected a finite value >= 0")));
  EXPECT_THAT(with([](GTDLambdaParams& p) { p.memory = 0; }),
              ThrowsMessage<InvalidParameter>(HasSubstr("GTDLambda: memory = 0: expected an integer >= 1")));
  EXPECT_THAT(with([](GTDLambdaParams& p) { p.trace.threshold = -1; }),
              ThrowsMessage<InvalidParameter>(HasSubstr("GTDLambda trace: threshold = -1")));
  GTDLambda gtd(params());
  const auto phi = episode_features();
  Transition t;
  t.rho = -1;
  EXPECT_THAT([&] { gtd.update(phi[0], phi[1], t); },
              ThrowsMessage<InvalidParameter>(HasSubstr("GTDLambda::update: rho = -1: expected a finite value >= 0")));
  t = Transition{};
  t.interest = 2;
  EXPECT_THAT([&] { gtd.update(phi[0], phi[1], t); },
              ThrowsMessage<InvalidParameter>(HasSubstr("GTDLambda::update: interest = 2: expected a value in [0, 1]")));
}

}  // namespace
}  // namespace horde
