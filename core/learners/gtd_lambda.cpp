#include "core/learners/gtd_lambda.h"

#include <string_view>

#include "core/check.h"
#include "core/learners/checks.h"

namespace horde {
namespace {

constexpr std::string_view kWhere = "GTDLambda";

const GTDLambdaParams& validated(const GTDLambdaParams& p) {
  require_at_least_one(kWhere, "memory", p.memory);
  require_positive(kWhere, "alpha_v", p.alpha_v);
  require_non_negative(kWhere, "alpha_w", p.alpha_w);
  validate(kWhere, p.trace);
  return p;
}

}  // namespace

GTDLambda::GTDLambda(const GTDLambdaParams& params)
    : params_(validated(params)), vw_(params.memory, params.alpha_v, params.alpha_w, true, params.trace) {}

void GTDLambda::start_episode() { vw_.start_episode(); }

Real GTDLambda::predict(const SparseVector& phi) const noexcept {
  Real sum = 0;
  for (std::size_t k = 0; k < phi.size(); ++k) sum += phi.value(k) * vw_.theta_at(phi.index(k));
  return sum;
}

Real GTDLambda::update(const SparseVector& phi, const SparseVector& phi_next, const Transition& t) {
  constexpr std::string_view where = "GTDLambda::update";
  if (!transition_is_valid(t)) check_transition(where, t);
  const bool bootstrap = t.gamma_next != 0;
  require_indices_below(where, "phi", phi, params_.memory);
  if (bootstrap) require_indices_below(where, "phi_next", phi_next, params_.memory);
  // e = ρ(Iφ + γλe), in the same pass as vᵀφ and wᵀφ (v and w as before this step: the
  // trace's bookkeeping never changes the true weights).
  if (bootstrap) vw_.prefetch(phi_next);  // read after the pass over φ
  vw_.decay(t.rho * t.gamma * t.lambda);
  Real w_phi = 0;
  const Real v_phi = vw_.add_scaled_and_dot(phi, 1, 0, t.rho * t.interest, &w_phi);
  vw_.settle();
  const Real v_next = bootstrap ? vw_.dot(phi_next, 1, 0) : Real(0);
  const Real delta = t.reward + (1 - t.gamma_next) * t.z + t.gamma_next * v_next - v_phi;
  const Real ew = vw_.trace_dot_w();  // new e, old w
  // v += α_v(δe − γ'(1−λ')(eᵀw)φ'), w += α_w(δe − (wᵀφ)φ): the δe parts deferred, the
  // corrections direct (they touch only φ' and φ).
  vw_.update(delta);
  const Real correction = params_.alpha_v * t.gamma_next * (1 - t.lambda_next) * ew;
  if (correction != 0) vw_.add_theta_scaled(phi_next, 1, 0, -correction);
  const Real w_correction = params_.alpha_w * w_phi;
  if (w_correction != 0) vw_.add_w_scaled(phi, 1, 0, -w_correction);
  return delta;
}

void GTDLambda::set_weights(std::span<const Real> v) {
  require_size("GTDLambda::set_weights", "weights", v.size(), vw_.memory());
  vw_.set_theta(v);
}

}  // namespace horde
