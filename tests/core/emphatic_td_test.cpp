#include "core/learners/emphatic_td.h"

#include "core/check.h"
#include "learner_test_data.h"

namespace horde {
namespace {

using test::episode_features;
using test::episode_transitions;
using test::expect_near_all;
using testing::HasSubstr;
using testing::ThrowsMessage;

EmphaticTDParams params() {
  EmphaticTDParams p;
  p.memory = 4;
  p.alpha = 0.1;
  p.trace.threshold = 0;
  return p;
}

// F = ρ_{t−1}γF + I, M = λI + (1−λ)F, e = ρ(γλe + Mφ), θ += αδe; θ0 = (0.5, -1, 2, 1).
TEST(EmphaticTD, ThreeHandComputedStepsWithFollowOnAndEmphasis) {
  EmphaticTD etd(params());
  etd.set_weights(std::vector<Real>{0.5, -1, 2, 1});
  const auto phi = episode_features();
  const auto t = episode_transitions();
  EXPECT_NEAR(etd.update(phi[0], phi[1], t[0]), 3.5, 1e-12);
  EXPECT_NEAR(etd.followon(), 0.8, 1e-12);  // F0 = I0
  EXPECT_NEAR(etd.emphasis(), 0.8, 1e-12);  // M0 = 0.7·0.8 + 0.3·0.8
  expect_near_all(test::dense_trace(etd.trace(), 4), {1.2, 0.6, 0, 0});
  expect_near_all(etd.weights(), {0.92, -0.79, 2.0, 1.0});
  EXPECT_NEAR(etd.update(phi[1], phi[2], t[1]), -0.81, 1e-12);
  EXPECT_NEAR(etd.followon(), 2.08, 1e-12);   // 1.5·0.9·0.8 + 1
  EXPECT_NEAR(etd.emphasis(), 1.432, 1e-12);  // 0.6·1 + 0.4·2.08
  expect_near_all(test::dense_trace(etd.trace(), 4), {0.324, 0.878, 1.432, 0});
  expect_near_all(etd.weights(), {0.893756, -0.861118, 1.884008, 1.0});
  EXPECT_NEAR(etd.update(phi[2], phi[3], t[2]), 0.115992, 1e-12);
  EXPECT_NEAR(etd.followon(), 1.332, 1e-12);  // 0.5·0.8·2.08 + 0.5
  EXPECT_NEAR(etd.emphasis(), 0.916, 1e-12);  // 0.5·0.5 + 0.5·1.332
  expect_near_all(test::dense_trace(etd.trace(), 4), {0.2592, 0.7024, 2.9776, 1.832});
  expect_near_all(etd.weights(), {0.89676251264, -0.85297072192, 1.91854577792, 1.0212497344});
}

TEST(EmphaticTD, EpisodeStartResetsTheFollowOnTrace) {
  EmphaticTD etd(params());
  const auto phi = episode_features();
  const auto t = episode_transitions();
  etd.update(phi[0], phi[1], t[0]);
  etd.update(phi[1], phi[2], t[1]);
  etd.start_episode();
  EXPECT_EQ(etd.trace().size(), 0u);
  etd.update(phi[1], phi[2], t[1]);
  EXPECT_NEAR(etd.followon(), 1.0, 1e-12);  // F = I: the previous ρ and F are forgotten
  EXPECT_NEAR(etd.emphasis(), 1.0, 1e-12);
}

TEST(EmphaticTD, RejectsBadParameters) {
  EmphaticTDParams p = params();
  p.alpha = 0;
  EXPECT_THAT([p] { EmphaticTD etd(p); },
              ThrowsMessage<InvalidParameter>(HasSubstr("EmphaticTD: alpha = 0: expected a finite value > 0")));
  p = params();
  p.memory = 0;
  EXPECT_THAT([p] { EmphaticTD etd(p); },
              ThrowsMessage<InvalidParameter>(HasSubstr("EmphaticTD: memory = 0: expected an integer >= 1")));
  EmphaticTD etd(params());
  const auto phi = episode_features();
  Transition t;
  t.gamma_next = 1.01;
  EXPECT_THAT([&] { etd.update(phi[0], phi[1], t); },
              ThrowsMessage<InvalidParameter>(HasSubstr("EmphaticTD::update: gamma_next = 1.01: expected a value in [0, 1]")));
  t = Transition{};
  t.reward = std::numeric_limits<Real>::quiet_NaN();
  EXPECT_THAT([&] { etd.update(phi[0], phi[1], t); },
              ThrowsMessage<InvalidParameter>(HasSubstr("EmphaticTD::update: reward = nan: expected a finite value")));
}

}  // namespace
}  // namespace horde
