#include "core/learners/emphatic_td.h"

#include <string_view>

#include "core/check.h"
#include "core/learners/checks.h"

namespace horde {
namespace {

constexpr std::string_view kWhere = "EmphaticTD";

const EmphaticTDParams& validated(const EmphaticTDParams& p) {
  require_at_least_one(kWhere, "memory", p.memory);
  require_positive(kWhere, "alpha", p.alpha);
  validate(kWhere, p.trace);
  return p;
}

}  // namespace

EmphaticTD::EmphaticTD(const EmphaticTDParams& params)
    : params_(validated(params)), theta_(params.memory, params.alpha, 0, false, params.trace) {}

void EmphaticTD::start_episode() {
  theta_.start_episode();
  followon_ = 0;
  emphasis_ = 0;
  previous_rho_ = 0;
}

Real EmphaticTD::predict(const SparseVector& phi) const noexcept {
  Real sum = 0;
  for (std::size_t k = 0; k < phi.size(); ++k) sum += phi.value(k) * theta_.theta_at(phi.index(k));
  return sum;
}

Real EmphaticTD::update(const SparseVector& phi, const SparseVector& phi_next, const Transition& t) {
  constexpr std::string_view where = "EmphaticTD::update";
  if (!transition_is_valid(t)) check_transition(where, t);
  const bool bootstrap = t.gamma_next != 0;
  require_indices_below(where, "phi", phi, params_.memory);
  if (bootstrap) require_indices_below(where, "phi_next", phi_next, params_.memory);
  if (bootstrap) theta_.prefetch(phi_next);  // read after the pass over φ
  followon_ = previous_rho_ * t.gamma * followon_ + t.interest;    // F_t
  emphasis_ = t.lambda * t.interest + (1 - t.lambda) * followon_;  // M_t
  theta_.decay(t.rho * t.gamma * t.lambda);                        // e = ρ(γλe + Mφ), reading θᵀφ
  const Real v_phi = theta_.add_scaled_and_dot(phi, 1, 0, t.rho * emphasis_, nullptr);
  theta_.settle();
  const Real v_next = bootstrap ? theta_.dot(phi_next, 1, 0) : Real(0);
  const Real delta = t.reward + (1 - t.gamma_next) * t.z + t.gamma_next * v_next - v_phi;
  theta_.update(delta);  // θ += αδe
  previous_rho_ = t.rho;
  return delta;
}

void EmphaticTD::set_weights(std::span<const Real> theta) {
  require_size("EmphaticTD::set_weights", "weights", theta.size(), theta_.memory());
  theta_.set_theta(theta);
}

}  // namespace horde
