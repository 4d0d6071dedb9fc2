#include "core/monitors/ude.h"

#include <cmath>

#include "core/learners/checks.h"

namespace horde {

Ude::Ude(Real beta) : beta_(beta) {
  require_rate("Ude", "beta", beta);
}

void Ude::reset() noexcept {
  tau_ = 0;
  mean_ = 0;
  var_ = 0;
  value_ = 0;
}

Real Ude::update(Real delta) {
  tau_ = (1 - beta_) * tau_ + beta_;
  const double b = beta_ / tau_;
  const double diff = delta - mean_;
  mean_ += b * diff;
  var_ = (1 - b) * (var_ + b * diff * diff);
  value_ = static_cast<Real>(std::abs(mean_) / (std::sqrt(var_) + 0.001));
  return value_;
}

}  // namespace horde
