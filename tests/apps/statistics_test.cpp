// Statistics over seeds (apps/horde/statistics.h) against hand-computed numbers: closed forms
// of the t distribution for 1 and 2 degrees of freedom, table quantiles, a paired test.
#include "apps/horde/statistics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace horde {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(IncompleteBeta, MatchesClosedForms) {
  EXPECT_NEAR(incomplete_beta(1, 1, 0.3), 0.3, 1e-14);                          // uniform
  EXPECT_NEAR(incomplete_beta(2, 1, 0.3), 0.09, 1e-14);                         // x^2
  EXPECT_NEAR(incomplete_beta(1, 2, 0.3), 1 - 0.49, 1e-14);                     // 1 - (1-x)^2
  EXPECT_NEAR(incomplete_beta(0.5, 0.5, 0.25), 2 / kPi * std::asin(0.5), 1e-12);  // arcsine law
  EXPECT_NEAR(incomplete_beta(3, 4, 0.6) + incomplete_beta(4, 3, 0.4), 1, 1e-13);
}

TEST(StudentT, CdfMatchesCauchyAndTwoDegreesOfFreedom) {
  for (double t : {-3.0, -0.5, 0.0, 1.0, 2.5}) {
    EXPECT_NEAR(student_t_cdf(t, 1), 0.5 + std::atan(t) / kPi, 1e-12) << t;
    EXPECT_NEAR(student_t_cdf(t, 2), 0.5 + t / (2 * std::sqrt(2 + t * t)), 1e-12) << t;
  }
}

TEST(StudentT, QuantilesMatchTheTables) {
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.7062047, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.975, 4), 2.7764451, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.975, 9), 2.2621572, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.975, 30), 2.0422725, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.025, 4), -2.7764451, 1e-6);
}

TEST(Summarize, MeanSdAndInterval) {
  const SampleSummary s = summarize({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_EQ(s.n, 8u);
  EXPECT_DOUBLE_EQ(s.mean, 5);
  EXPECT_NEAR(s.sd, std::sqrt(32.0 / 7), 1e-12);
  const double half = 2.3646243 * std::sqrt(32.0 / 7) / std::sqrt(8.0);  // t(0.975, 7) = 2.3646243
  EXPECT_NEAR(s.ci_low, 5 - half, 1e-6);
  EXPECT_NEAR(s.ci_high, 5 + half, 1e-6);
  const SampleSummary one = summarize({3});
  EXPECT_EQ(one.mean, 3);
  EXPECT_TRUE(std::isnan(one.sd));
  EXPECT_TRUE(std::isnan(one.ci_low));
}

TEST(PairedTTest, HandComputedPValue) {
  // Differences 1, 2, 6: mean 3, sd sqrt(7), t = 3 / (sqrt(7) / sqrt(3)), t^2 = 27/7; with 2
  // degrees of freedom P(|T| > t) = 1 - t / sqrt(2 + t^2) = 1 - sqrt(27/41).
  const auto test = paired_t_test({10, 20, 30}, {11, 22, 36});
  ASSERT_TRUE(test);
  EXPECT_EQ(test->n, 3u);
  EXPECT_NEAR(test->t, std::sqrt(27.0 / 7), 1e-12);
  EXPECT_NEAR(test->p, 1 - std::sqrt(27.0 / 41), 1e-12);
  // Five pairs whose t is the 0.975 quantile of t(4): p = 0.05.
  const double q = 2.7764451, sd = std::sqrt(2.5);  // differences 1..5 + c: sd sqrt(2.5)
  const double c = q * sd / std::sqrt(5.0) - 3;
  const auto at_005 = paired_t_test({0, 0, 0, 0, 0}, {1 + c, 2 + c, 3 + c, 4 + c, 5 + c});
  ASSERT_TRUE(at_005);
  EXPECT_NEAR(at_005->p, 0.05, 1e-7);
}

TEST(PairedTTest, EdgeCases) {
  EXPECT_FALSE(paired_t_test({1}, {2}));
  const auto same = paired_t_test({1, 2}, {1, 2});
  ASSERT_TRUE(same);
  EXPECT_EQ(same->p, 1);
  const auto shifted = paired_t_test({1, 2}, {2, 3});
  ASSERT_TRUE(shifted);
  EXPECT_EQ(shifted->p, 0);
  EXPECT_THROW(paired_t_test({1, 2}, {1}), std::invalid_argument);
}

}  // namespace
}  // namespace horde
