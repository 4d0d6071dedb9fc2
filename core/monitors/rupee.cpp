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
  hd_.assign(memory_, Pair{});
}

void Rupee::reset() noexcept {
  std::fill(hd_.begin(), hd_.end(), Pair{});
  kappa_ = 1;
  product_ = 0;
  tau_ = 0;
  value_ = 0;
  steps_ = 0;
}

void Rupee::refresh() noexcept {
  double p = 0;
  for (Pair& x : hd_) {
    x.d = static_cast<Real>(kappa_ * x.d);
    p += static_cast<double>(x.h) * x.d;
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
    for (Pair& x : hd_) x.d = 0;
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
    hd_[i].h += dh;
    p += static_cast<double>(dh) * hd_[i].d;
  }
  product_ = p;
  if (++steps_ % refresh_every_ == 0) refresh();  // bound the drift of P
  value_ = static_cast<Real>(std::sqrt(std::abs(kappa_ * product_)));
  return value_;
}

template <class Self, class Archive>
void Rupee::scalars(Self& self, Archive& a) {
  a.io(self.kappa_);
  a.io(self.product_);
  a.io(self.tau_);
  a.io(self.value_);
  a.io(self.steps_);
}

// h and D go to the checkpoint as two sparse vectors (zero outside the features the demon has
// seen), as they did when they were stored apart.
void Rupee::save(StateWriter& out) const {
  std::vector<Real> h(hd_.size()), d(hd_.size());
  for (std::size_t i = 0; i < hd_.size(); ++i) {
    h[i] = hd_[i].h;
    d[i] = hd_[i].d;
  }
  out.sparse(h);
  out.sparse(d);
  scalars(*this, out);
}

void Rupee::load(StateReader& in) {
  std::vector<Real> h(hd_.size()), d(hd_.size());
  in.sparse(h);
  in.sparse(d);
  if (h.size() != hd_.size() || d.size() != hd_.size()) in.fail("a RUPEE monitor of another size");
  for (std::size_t i = 0; i < hd_.size(); ++i) hd_[i] = Pair{h[i], d[i]};
  scalars(*this, in);
}

}  // namespace horde
