#include "apps/horde/statistics.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace horde {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The continued fraction of I_x(a, b) by the modified Lentz method.
double beta_fraction(double a, double b, double x) {
  constexpr double tiny = 1e-300, epsilon = 1e-15;
  double c = 1, d = 1 - (a + b) * x / (a + 1);
  if (std::abs(d) < tiny) d = tiny;
  d = 1 / d;
  double h = d;
  for (int m = 1; m <= 500; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((a + m2 - 1) * (a + m2));
    for (int half = 0; half < 2; ++half) {
      d = 1 + aa * d;
      if (std::abs(d) < tiny) d = tiny;
      c = 1 + aa / c;
      if (std::abs(c) < tiny) c = tiny;
      d = 1 / d;
      const double delta = c * d;
      h *= delta;
      if (half == 1 && std::abs(delta - 1) < epsilon) return h;
      aa = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1));
    }
  }
  return h;
}

}  // namespace

SampleSummary summarize(const std::vector<double>& x) {
  SampleSummary s;
  s.n = x.size();
  if (s.n == 0) return {0, kNaN, kNaN, kNaN, kNaN};
  double sum = 0;
  for (double v : x) sum += v;
  s.mean = sum / static_cast<double>(s.n);
  if (s.n < 2) {
    s.sd = s.ci_low = s.ci_high = kNaN;
    return s;
  }
  double ss = 0;
  for (double v : x) ss += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(ss / static_cast<double>(s.n - 1));
  const double half = student_t_quantile(0.975, static_cast<double>(s.n - 1)) * s.sd / std::sqrt(static_cast<double>(s.n));
  s.ci_low = s.mean - half;
  s.ci_high = s.mean + half;
  return s;
}

double incomplete_beta(double a, double b, double x) {
  if (a <= 0 || b <= 0 || x < 0 || x > 1) throw std::domain_error("incomplete_beta: a, b > 0 and 0 <= x <= 1");
  if (x == 0 || x == 1) return x;
  const double log_front = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  const double front = std::exp(log_front);
  // The fraction converges fast for x < (a+1)/(a+b+2); use the symmetry I_x(a,b) = 1 - I_{1-x}(b,a) beyond.
  if (x < (a + 1) / (a + b + 2)) return front * beta_fraction(a, b, x) / a;
  return 1 - front * beta_fraction(b, a, 1 - x) / b;
}

double student_t_cdf(double t, double df) {
  if (std::isinf(t)) return t > 0 ? 1 : 0;
  const double tail = 0.5 * incomplete_beta(df / 2, 0.5, df / (df + t * t));  // P(T > |t|)
  return t >= 0 ? 1 - tail : tail;
}

double student_t_quantile(double p, double df) {
  if (p <= 0 || p >= 1) throw std::domain_error("student_t_quantile: 0 < p < 1");
  double low = -1, high = 1;
  while (student_t_cdf(low, df) > p) low *= 2;
  while (student_t_cdf(high, df) < p) high *= 2;
  while (high - low > 1e-12 * std::max(1.0, std::abs(low))) {
    const double mid = 0.5 * (low + high);
    (student_t_cdf(mid, df) < p ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

std::optional<PairedTest> paired_t_test(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) throw std::invalid_argument("paired_t_test: samples of unequal sizes");
  if (a.size() < 2) return std::nullopt;
  std::vector<double> d;
  for (std::size_t k = 0; k < a.size(); ++k) d.push_back(b[k] - a[k]);
  const SampleSummary s = summarize(d);
  PairedTest test;
  test.n = d.size();
  if (s.sd == 0) {
    test.t = s.mean == 0 ? 0 : std::copysign(std::numeric_limits<double>::infinity(), s.mean);
    test.p = s.mean == 0 ? 1 : 0;
    return test;
  }
  test.t = s.mean / (s.sd / std::sqrt(static_cast<double>(test.n)));
  test.p = incomplete_beta((static_cast<double>(test.n) - 1) / 2, 0.5,
                           (static_cast<double>(test.n) - 1) / (static_cast<double>(test.n) - 1 + test.t * test.t));
  return test;
}

}  // namespace horde
