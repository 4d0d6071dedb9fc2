#include "core/monitors/ude.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/check.h"

namespace horde {
namespace {

// τ = .9τ + .1, b = .1/τ, m += b(δ − m), var = (1 − b)(var + b(δ − m_old)²),
// UDE = |m|/(sqrt(var) + .001), for δ = 1, 3, −2.
TEST(Ude, ThreeHandComputedSteps) {
  Ude ude(0.1);
  EXPECT_NEAR(ude.update(1), 1000, 1e-9);  // b = 1: m = 1, var = 0
  EXPECT_NEAR(ude.mean(), 1, 1e-15);
  EXPECT_NEAR(ude.update(3), 2.053424204904274, 1e-12);
  EXPECT_NEAR(ude.mean(), 2.052631578947368, 1e-12);   // 1 + (.1/.19)·2
  EXPECT_NEAR(ude.variance(), 0.997229916897507, 1e-12);
  EXPECT_NEAR(ude.update(-2), 0.263910994001023, 1e-12);
  EXPECT_NEAR(ude.variance(), 4.453370732969322, 1e-12);
  ude.reset();
  EXPECT_NEAR(ude.update(-4), 4000, 1e-9);
}

TEST(Ude, RejectsBadRate) {
  EXPECT_THAT([] { Ude u(0); }, testing::ThrowsMessage<InvalidParameter>(testing::HasSubstr("Ude: beta = 0: expected a value in (0, 1]")));
  EXPECT_THAT([] { Ude u(1.5); }, testing::ThrowsMessage<InvalidParameter>(testing::HasSubstr("Ude: beta = 1.5")));
}

}  // namespace
}  // namespace horde
