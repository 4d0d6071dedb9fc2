#include "core/monitors/rupee.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/check.h"
#include "core/horde/state_archive.h"
#include "core/learners/checks.h"

namespace horde {
namespace {

constexpr std::string_view kWhere = "Rupee";
constexpr double kSmallestScale = 1e-30;  // renormalise d̄ = κ·D before κ underflows

}  // namespace

Rupee::Rupee(const RupeeParams& params)
    : memory_(params.memory),
      alpha_h_(params.alpha_h.value_or(5 * params.alpha)),
      beta0_(params.beta0.value_or(params.alpha / 30)),
      refresh_every_(params.refresh_every) {
  require_at_least_one(kWhere, "memory", params.memory);
  require_positive(kWhere, "alpha", params.alpha);
  require_positive(kWhere, "alpha_h", alpha_h_);
  require_rate(kWhere, "beta0", beta0_);
  require_at_least_one(kWhere, "refresh_every", static_cast<long long>(params.refresh_every));
  h_.assign(memory_, Real(0));
  d_.assign(memory_, Real(0));
}

void Rupee::reset() noexcept {
  std::fill(h_.begin(), h_.end(), Real(0));
  std::fill(d_.begin(), d_.end(), Real(0));
  kappa_ = 1;
  product_ = 0;
  tau_ = 0;
  value_ = 0;
  steps_ = 0;
}

void Rupee::refresh() noexcept {
  double p = 0;
  for (std::size_t i = 0; i < d_.size(); ++i) {
    d_[i] = static_cast<Real>(kappa_ * d_[i]);
    p += static_cast<double>(h_[i]) * d_[i];
  }
  kappa_ = 1;
  product_ = p;
}

Real Rupee::update(Real delta, const SparseVector& phi, const LazyTrace& e) {
  if (e.memory() != memory_) {
    std::ostringstream msg;
    msg << "Rupee::update: trace memory = " << e.memory() << ": expected " << memory_;
    throw InvalidParameter(msg.str());
  }
  return update_entries(delta, phi, [&](auto&& f) { e.for_each(f); });
}

double Rupee::begin_step() {
  // d̄ = (1−β)d̄ + βδe with τ = (1−β₀)τ + β₀, β = β₀/τ; stored as κ·D.
  tau_ = (1 - beta0_) * tau_ + beta0_;
  const double beta = beta0_ / tau_;
  kappa_ *= 1 - beta;
  if (kappa_ == 0) {  // β = 1 (the first step): the old d̄ is forgotten entirely
    std::fill(d_.begin(), d_.end(), Real(0));
    kappa_ = 1;
    product_ = 0;
  } else if (kappa_ < kSmallestScale) {
    refresh();
  }
  return beta / kappa_;
}

Real Rupee::end_step(const SparseVector& phi, double h_phi, double p) {
  const double h_cut = -alpha_h_ * h_phi;  // h_i += h_cut·φ_i
  for (std::size_t k = 0; k < phi.size(); ++k) {
    const Index i = phi.index(k);
    const Real dh = static_cast<Real>(h_cut * phi.value(k));
    h_[i] += dh;
    p += static_cast<double>(dh) * d_[i];
  }
  product_ = p;
  if (++steps_ % refresh_every_ == 0) refresh();  // bound the drift of P
  value_ = static_cast<Real>(std::sqrt(std::abs(kappa_ * product_)));
  return value_;
}

template <class Self, class Archive>
void Rupee::fields(Self& self, Archive& a) {
  a.sparse(self.h_);  // zero outside the features the demon has seen
  a.sparse(self.d_);
  a.io(self.kappa_);
  a.io(self.product_);
  a.io(self.tau_);
  a.io(self.value_);
  a.io(self.steps_);
}

void Rupee::save(StateWriter& out) const { fields(*this, out); }

void Rupee::load(StateReader& in) { fields(*this, in); }

}  // namespace horde
