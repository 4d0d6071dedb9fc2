#include "core/learners/gq_lambda.h"

#include "core/check.h"
#include "learner_test_data.h"

namespace horde {
namespace {

using test::episode_transitions;
using test::expect_near_all;
using test::features;
using testing::HasSubstr;
using testing::ThrowsMessage;

GQLambdaParams params() {
  GQLambdaParams p;
  p.state_memory = 3;
  p.actions = 2;
  p.alpha_theta = 0.1;
  p.alpha_w = 0.05;
  p.trace.threshold = 0;
  return p;
}

// State features s0 = (1, .5, 0), s1 = (0, 1, 2), s2 = (1, 0, 1), s3 = (0, 3, 0); weight of
// (feature i, action a) at i·2 + a. Actions 1, 0, 1; targets π(·|s1) = (.3, .7),
// π(·|s2) = (.6, .4); θ0 = (.5, -1, 2, 1, -.5, .25). e = Iφ(S,A) + γλρe,
// θ += α_θ(δe − γ'(1−λ')(wᵀe)φ̄'), w += α_w(δe − (wᵀφ(S,A))φ(S,A)), α_θ = .1, α_w = .05.
TEST(GQLambda, ThreeHandComputedStepsWithExpectedTargetFeatures) {
  GQLambda gq(params());
  gq.set_weights(std::vector<Real>{0.5, -1, 2, 1, -0.5, 0.25});
  const std::vector<SparseVector> s = {features({{0, 1}, {1, 0.5}}), features({{1, 1}, {2, 2}}),
                                       features({{0, 1}, {2, 1}}), features({{1, 3}})};
  const std::vector<std::vector<Real>> target = {{0.3, 0.7}, {0.6, 0.4}, {0.5, 0.5}};
  const auto t = episode_transitions();
  // δ0 = .3 + .1·5 + .9·(.3·(1 + 2·(-.5)) + .7·(1 + 2·.25)) − (-1 + .5·1) = 2.515.
  EXPECT_NEAR(gq.update(s[0], 1, target[0], s[1], t[0]), 2.515, 1e-12);
  expect_near_all(test::dense_trace(gq.trace(), 6), {0, 0.8, 0, 0.4, 0, 0});
  expect_near_all(gq.weights(), {0.5, -0.7988, 2.0, 1.1006, -0.5, 0.25});
  expect_near_all(gq.correction_weights(), {0, 0.1006, 0, 0.0503, 0, 0});
  EXPECT_NEAR(gq.update(s[1], 0, target[1], s[2], t[1]), -1.175616, 1e-12);
  expect_near_all(test::dense_trace(gq.trace(), 6), {0, 0.216, 1.0, 0.108, 2.0, 0});
  expect_near_all(gq.weights(), {0.499348112, -0.8246278976, 1.8824384, 1.0879033472, -0.735775088, 0.249565408});
  expect_near_all(gq.correction_weights(), {0, 0.0879033472, -0.0587808, 0.0439516736, -0.1175616, 0});
  // Termination (γ' = 0): no bootstrap, z = 2 paid in full.
  EXPECT_NEAR(gq.update(s[2], 1, target[2], s[3], t[2]), 3.5750624896, 1e-12);
  expect_near_all(test::dense_trace(gq.trace(), 6), {0, 0.6728, 0.8, 0.0864, 1.6, 0.5});
  expect_near_all(gq.weights(), {0.499348112, -0.584097693299712, 2.168443399168, 1.118791887110144,
                                 -0.163765089664, 0.42831853248});
  expect_near_all(gq.correction_weights(), {0, 0.203773281990144, 0.084221699584, 0.059395943555072,
                                            0.168443399168, 0.08498139488});
  std::vector<Real> q(2);
  gq.action_values(s[1], q);
  EXPECT_NEAR(q[0], gq.predict(s[1], 0), 1e-15);
  EXPECT_NEAR(q[1], 1.118791887110144 + 2 * 0.42831853248, 1e-12);  // θ(1, 1) + 2θ(2, 1)
}

TEST(GQLambda, RejectsBadParametersAndInputs) {
  auto with = [](auto change) {
    GQLambdaParams p = params();
    change(p);
    return [p] { GQLambda gq(p); };
  };
  EXPECT_THAT(with([](GQLambdaParams& p) { p.actions = 0; }),
              ThrowsMessage<InvalidParameter>(HasSubstr("GQLambda: actions = 0: expected an integer >= 1")));
  EXPECT_THAT(with([](GQLambdaParams& p) { p.state_memory = 0; }),
              ThrowsMessage<InvalidParameter>(HasSubstr("GQLambda: state_memory = 0: expected an integer >= 1")));
  EXPECT_THAT(with([](GQLambdaParams& p) { p.alpha_theta = -0.01; }),
              ThrowsMessage<InvalidParameter>(HasSubstr("GQLambda: alpha_theta = -0.01: expected a finite value > 0")));
  EXPECT_THAT(with([](GQLambdaParams& p) { p.state_memory = 1u << 30; p.actions = 4; }),
              ThrowsMessage<InvalidParameter>(HasSubstr("GQLambda: state_memory * actions = 4294967296: expected below 2^31")));
  GQLambda gq(params());
  const SparseVector s = features({{0, 1}});
  const std::vector<Real> target = {0.5, 0.5};
  EXPECT_THAT([&] { gq.update(s, 2, target, s, Transition{}); },
              ThrowsMessage<InvalidParameter>(HasSubstr("GQLambda::update: action = 2: expected an action in [0, 2)")));
  EXPECT_THAT([&] { gq.update(s, 0, std::vector<Real>{1}, s, Transition{}); },
              ThrowsMessage<InvalidParameter>(HasSubstr("GQLambda::update: target_next size = 1: expected 2")));
  EXPECT_THAT([&] { gq.update(features({{3, 1}}), 0, target, s, Transition{}); },
              ThrowsMessage<std::out_of_range>(HasSubstr("GQLambda::update: phi has index 3 >= memory 3")));
}

}  // namespace
}  // namespace horde
