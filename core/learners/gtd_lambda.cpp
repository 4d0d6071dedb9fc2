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

void GTDLambda::start_episode() {
  release();
  vw_.start_episode();
}

Real GTDLambda::predict(const SparseVector& phi) const noexcept {
  if (held_.matches(phi)) return static_cast<Real>(held_.theta_dot());  // the usual call: φ' of the last update
  release();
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
  // The held path needs e's add to be c·φ with c > 0, a decay without renormalisation or reset
  // that leaves every held entry above the threshold, no exact refresh of eᵀw in this step, and
  // φ holdable (held_features.h).
  const Real c = t.rho * t.interest, decay = t.rho * t.gamma * t.lambda;
  Real shift = vw_.trace().held_shift(decay);
  if (c > 0 && shift != 0 && held_.survives_decay(vw_, decay) && !vw_.refresh_due()) {
    if (!held_.matches(phi)) shift = held_.hold(vw_, phi) ? vw_.trace().held_shift(decay) : Real(0);  // holding moves bins
    if (shift != 0) return held_update(phi, phi_next, t, bootstrap, shift);
  }
  release();
  return ordinary_update(phi, phi_next, t, bootstrap);
}

Real GTDLambda::held_update(const SparseVector& phi, const SparseVector& phi_next, const Transition& t, bool bootstrap,
                            Real shift) {
  // The ordinary step below with φ = P held: e += c·φ, vᵀφ, wᵀφ, the changes of eᵀw and the
  // corrections on φ and φ' are scalars; only the positions where φ' differs from φ are read.
  // Whatever cannot stay held is released, and the rest of the step is the ordinary one.
  if (bootstrap) held_.prepare(vw_, phi_next);
  const double sum_before = vw_.trace().sum();
  vw_.decay(t.rho * t.gamma * t.lambda);
  if (shift != 1) held_.shifted(shift, sum_before);  // the trace renormalised, keeping P held
  held_.add(vw_, t.rho * t.interest);
  const Real v_phi = static_cast<Real>(held_.theta_dot());
  const Real w_phi = static_cast<Real>(held_.w_dot());
  if (!held_.settle_is_safe(vw_)) release();  // the cap may reach φ's entries
  vw_.begin_settle();
  // While the evicted entries' lines arrive: whether φ' can be held (the cap changes nothing to
  // that), and vᵀφ' from the positions that differ.
  double theta_next = 0;
  bool moving = bootstrap && !held_.empty() && held_.next_is_holdable(vw_, phi_next, theta_next);
  vw_.finish_settle();
  if (bootstrap && !moving) release();
  const Real v_next = !bootstrap ? Real(0) : moving ? static_cast<Real>(theta_next) : vw_.dot(phi_next, 1, 0);
  const Real delta = t.reward + (1 - t.gamma_next) * t.z + t.gamma_next * v_next - v_phi;
  const Real ew = vw_.trace_dot_w();
  vw_.update(delta);  // no refresh in this step (update() checked)
  if (!held_.empty()) held_.updated(vw_, delta);
  const Real w_correction = params_.alpha_w * w_phi;
  if (held_.empty()) {
    if (w_correction != 0) vw_.add_w_scaled(phi, 1, 0, -w_correction);
  } else {
    held_.correct_w(vw_, w_correction);
  }
  if (!moving || !held_.move(vw_, phi_next)) release();  // P becomes φ', or nothing is held
  const Real correction = params_.alpha_v * t.gamma_next * (1 - t.lambda_next) * ew;
  if (held_.empty()) {
    if (correction != 0) vw_.add_theta_scaled(phi_next, 1, 0, -correction);
  } else {
    held_.correct_theta(correction);
  }
  return delta;
}

Real GTDLambda::ordinary_update(const SparseVector& phi, const SparseVector& phi_next, const Transition& t,
                                bool bootstrap) {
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

std::span<const Real> GTDLambda::weights() const {
  release();
  return vw_.theta_span();
}

std::span<const Real> GTDLambda::correction_weights() const {
  release();
  return vw_.w_span();
}

const LazyTrace& GTDLambda::trace() const {
  release();
  return vw_.trace();
}

void GTDLambda::set_weights(std::span<const Real> v) {
  require_size("GTDLambda::set_weights", "weights", v.size(), vw_.memory());
  release();
  vw_.set_theta(v);
}

}  // namespace horde
