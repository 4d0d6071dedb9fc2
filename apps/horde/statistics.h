// Statistics over seeds for `horde report`: mean, sample standard deviation, the 95 %
// confidence interval of the mean (Student's t with n-1 degrees of freedom) and the paired
// t-test. The t distribution is computed here, through the regularized incomplete beta
// function (continued fraction, Numerical Recipes §6.4): no external library.
//   P(|T| > t) = I_{df/(df+t²)}(df/2, 1/2)
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace horde {

// A sample's summary; sd and the interval are NaN where n is too small (n < 2).
struct SampleSummary {
  std::size_t n = 0;  // sample size
  double mean = 0;    // arithmetic mean (NaN when n = 0)
  double sd = 0;      // sample standard deviation (n-1 denominator)
  double ci_low = 0;  // 95 % confidence interval of the mean, lower end
  double ci_high = 0; // and upper end
};

// The summary of `x`.
SampleSummary summarize(const std::vector<double>& x);

// The regularized incomplete beta function I_x(a, b), for a, b > 0 and 0 <= x <= 1.
double incomplete_beta(double a, double b, double x);

// P(T <= t) for Student's t with `df` > 0 degrees of freedom.
double student_t_cdf(double t, double df);

// The t with P(T <= t) = p, 0 < p < 1 (bisection on the CDF, to 1e-12).
double student_t_quantile(double p, double df);

// A paired t-test of b - a: the pairs, the statistic and the two-sided p-value.
struct PairedTest {
  std::size_t n = 0;  // number of pairs
  double t = 0;       // mean difference / its standard error (±inf when every difference is equal and not 0)
  double p = 1;       // two-sided p-value
};

// The paired test of equal-length samples (element k of `a` with element k of `b`); nullopt
// for fewer than two pairs.
std::optional<PairedTest> paired_t_test(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace horde
