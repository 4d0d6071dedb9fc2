#include "core/monitors/ude.h"

#include <cmath>

#include "core/horde/state_archive.h"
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

template <class Self, class Archive>
void Ude::fields(Self& self, Archive& a) {
  a.io(self.tau_);
  a.io(self.mean_);
  a.io(self.var_);
  a.io(self.value_);
}

void Ude::save(StateWriter& out) const { fields(*this, out); }

void Ude::load(StateReader& in) { fields(*this, in); }

}  // namespace horde
