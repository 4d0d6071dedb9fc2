#include "core/learners/greedy_gq.h"

#include "core/check.h"
#include "learner_test_data.h"

namespace horde {
namespace {

using test::episode_transitions;
using test::expect_near_all;
using test::features;
using testing::HasSubstr;
using testing::ThrowsMessage;

GreedyGQParams params() {
  GreedyGQParams p;
  p.state_memory = 3;
  p.actions = 3;
  p.alpha_theta = 0.1;
  p.alpha_w = 0.05;
  p.trace.threshold = 0;
  return p;
}

// Paper Algorithm 1 by hand. State features s0 = (1, .5, 0), s1 = (0, 1, 2), s2 = (1, 0, 1),
// s3 = (0, 3, 0); weight of (i, a) at i·3 + a; θ0 rows (1, 0, 1), (0, .5, 0), (.5, -.5, .25).
TEST(GreedyGQ, ThreeHandComputedStepsTiesAndTheTraceCut) {
  GreedyGQ gq(params());
  gq.set_weights(std::vector<Real>{1, 0, 1, 0, 0.5, 0, 0.5, -0.5, 0.25});
  const std::vector<SparseVector> s = {features({{0, 1}, {1, 0.5}}), features({{1, 1}, {2, 2}}),
                                       features({{0, 1}, {2, 1}}), features({{1, 3}})};
  const auto t = episode_transitions();  // their ρ is ignored: Greedy-GQ computes its own
  // Step 0: Q(s0, ·) = (1, .25, 1): a tie between actions 0 and 2 goes to 0 = A*. A = 0, so
  // ρ = 1/π_b = 1/.5. Q(s1, ·) = (1, -.5, .5): A*' = 0. δ = .3 + .1·5 + .9·1 − 1 = .7.
  EXPECT_EQ(gq.greedy_action(s[0]), 0u);
  EXPECT_NEAR(gq.update(s[0], 0, 0.5, s[1], t[0]), 0.7, 1e-12);
  EXPECT_EQ(gq.last_greedy_action(), 0u);
  EXPECT_NEAR(gq.last_rho(), 2.0, 1e-15);
  expect_near_all(test::dense_trace(gq.trace(), 9), {0.8, 0, 0, 0.4, 0, 0, 0, 0, 0});
  expect_near_all(gq.weights(), {1.056, 0, 1, 0.028, 0.5, 0, 0.5, -0.5, 0.25});
  expect_near_all(gq.correction_weights(), {0.028, 0, 0, 0.014, 0, 0, 0, 0, 0});
  // Step 1: greedy again (Q(s1, ·) = (1.028, -.5, .5)), π_b = .8, ρ = 1.25: e = Iφ + γλρe.
  EXPECT_NEAR(gq.update(s[1], 0, 0.8, s[2], t[1]), 0.2168, 1e-12);
  EXPECT_NEAR(gq.last_rho(), 1.25, 1e-15);
  expect_near_all(test::dense_trace(gq.trace(), 9), {0.54, 0, 0, 1.27, 0, 0, 2.0, 0, 0});
  expect_near_all(gq.weights(), {1.0663912, 0, 1, 0.0555336, 0.5, 0, 0.542044, -0.5, 0.25});
  expect_near_all(gq.correction_weights(), {0.0338536, 0, 0, 0.0270668, 0, 0, 0.02028, 0, 0});
  // Step 2: A = 1 but A* = 0, so ρ = 0 cuts the trace: e = Iφ(s2, 1) only. Terminal.
  EXPECT_NEAR(gq.update(s[2], 1, 0.3, s[3], t[2]), 3.5, 1e-12);
  EXPECT_EQ(gq.last_greedy_action(), 0u);
  EXPECT_EQ(gq.last_rho(), 0.0);
  expect_near_all(test::dense_trace(gq.trace(), 9), {0, 0.5, 0, 0, 0, 0, 0, 0.5, 0});
  EXPECT_EQ(gq.trace().size(), 2u);
  expect_near_all(gq.weights(), {1.0663912, 0.175, 1, 0.0555336, 0.5, 0, 0.542044, -0.325, 0.25});
  expect_near_all(gq.correction_weights(), {0.0338536, 0.0875, 0, 0.0270668, 0, 0, 0.02028, 0.0875, 0});
}

TEST(GreedyGQ, AllEqualValuesPickActionZero) {
  GreedyGQ gq(params());
  EXPECT_EQ(gq.greedy_action(features({{0, 1}, {2, 1}})), 0u);
  std::vector<Real> theta(9, 0);
  theta[2 * 3 + 1] = 1;  // feature 2 prefers action 1
  theta[2 * 3 + 2] = 1;  // ... and 2 equally: the lower index wins
  gq.set_weights(theta);
  EXPECT_EQ(gq.greedy_action(features({{0, 1}, {2, 1}})), 1u);
}

TEST(GreedyGQ, RejectsBadParametersAndInputs) {
  auto with = [](auto change) {
    GreedyGQParams p = params();
    change(p);
    return [p] { GreedyGQ gq(p); };
  };
  EXPECT_THAT(with([](GreedyGQParams& p) { p.actions = 0; }),
              ThrowsMessage<InvalidParameter>(HasSubstr("GreedyGQ: actions = 0: expected an integer >= 1")));
  EXPECT_THAT(with([](GreedyGQParams& p) { p.alpha_theta = -1; }),
              ThrowsMessage<InvalidParameter>(HasSubstr("GreedyGQ: alpha_theta = -1: expected a finite value > 0")));
  EXPECT_THAT(with([](GreedyGQParams& p) { p.alpha_w = std::numeric_limits<Real>::infinity(); }),
              ThrowsMessage<InvalidParameter>(HasSubstr("GreedyGQ: alpha_w = inf: expected a finite value >= 0")));
  GreedyGQ gq(params());
  const SparseVector s = features({{0, 1}});
  EXPECT_THAT([&] { gq.update(s, 0, 0, s, Transition{}); },
              ThrowsMessage<InvalidParameter>(HasSubstr("GreedyGQ::update: behaviour_prob = 0: expected a probability in (0, 1]")));
  EXPECT_THAT([&] { gq.update(s, 3, 0.5, s, Transition{}); },
              ThrowsMessage<InvalidParameter>(HasSubstr("GreedyGQ::update: action = 3: expected an action in [0, 3)")));
  Transition t;
  t.lambda = 2;
  EXPECT_THAT([&] { gq.update(s, 0, 0.5, s, t); },
              ThrowsMessage<InvalidParameter>(HasSubstr("GreedyGQ::update: lambda = 2: expected a value in [0, 1]")));
}

}  // namespace
}  // namespace horde
