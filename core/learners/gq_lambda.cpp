#include "core/learners/gq_lambda.h"

#include <string_view>

#include "core/check.h"
#include "core/learners/checks.h"
#include "core/learners/interleaved.h"

namespace horde {
namespace {

constexpr std::string_view kWhere = "GQLambda";

const GQLambdaParams& validated(const GQLambdaParams& p) {
  require_state_action_memory(kWhere, p.state_memory, p.actions);
  require_positive(kWhere, "alpha_theta", p.alpha_theta);
  require_non_negative(kWhere, "alpha_w", p.alpha_w);
  validate(kWhere, p.trace);
  return p;
}

// Σ_k φ_k Σ_b π(b) θ[i_k·A + b] = θᵀφ̄' without forming φ̄'.
Real expected_value(const Real* theta, const SparseVector& phi, std::span<const Real> pi, Index actions) noexcept {
  const Index* idx = phi.indices();
  const Real* val = phi.values();
  Real sum = 0;
  for (std::size_t k = 0; k < phi.size(); ++k) {
    const Real* row = theta + static_cast<std::size_t>(idx[k]) * actions;
    Real q = 0;
    for (Index b = 0; b < actions; ++b) q += pi[b] * row[b];
    sum += val[k] * q;
  }
  return sum;
}

}  // namespace

GQLambda::GQLambda(const GQLambdaParams& params)
    : params_(validated(params)),
      tw_(static_cast<std::size_t>(params.state_memory) * params.actions, params.alpha_theta, params.alpha_w, true,
          params.trace) {}

void GQLambda::start_episode() { tw_.start_episode(); }

Real GQLambda::predict(const SparseVector& phi, Index action) const noexcept {
  Real sum = 0;
  for (std::size_t k = 0; k < phi.size(); ++k)
    sum += phi.value(k) * tw_.theta_at(state_action_index(phi.index(k), action, params_.actions));
  return sum;
}

void GQLambda::action_values(const SparseVector& phi, std::span<Real> out) const noexcept {
  tw_.flush_rows(phi, params_.actions);  // logically const: applies deferred updates
  horde::action_values(tw_.theta(), phi, params_.actions, out.data());
}

Real GQLambda::update(const SparseVector& phi, Index action, std::span<const Real> target_next,
                      const SparseVector& phi_next, const Transition& t) {
  constexpr std::string_view where = "GQLambda::update";
  const Index A = params_.actions;
  if (!transition_is_valid(t)) check_transition(where, t);
  require_action(where, action, A);
  require_indices_below(where, "phi", phi, params_.state_memory);
  tw_.prefetch(phi, A, action);  // for add_scaled_and_dot below, after the pass over φ'
  const bool bootstrap = t.gamma_next != 0;
  if (bootstrap) {
    require_size(where, "target_next", target_next.size(), A);
    require_indices_below(where, "phi_next", phi_next, params_.state_memory);
    tw_.flush_rows(phi_next, A);
  }
  const Real q_next = bootstrap ? expected_value(tw_.theta(), phi_next, target_next, A) : Real(0);
  // e = Iφ(S,A) + γλρe, in the pass that reads θᵀφ(S,A) and wᵀφ(S,A) (before this step's update)
  tw_.decay(t.gamma * t.lambda * t.rho);
  Real w_phi = 0;
  const Real q = tw_.add_scaled_and_dot(phi, A, action, t.interest, &w_phi);
  tw_.settle();
  const Real delta = t.reward + (1 - t.gamma_next) * t.z + t.gamma_next * q_next - q;
  const Real ew = tw_.trace_dot_w();  // new e, old w
  tw_.update(delta);                  // the δe parts of θ and w, deferred
  const Real correction = params_.alpha_theta * t.gamma_next * (1 - t.lambda_next) * ew;
  if (bootstrap && correction != 0) {  // θ −= α_θ γ'(1−λ')(wᵀe) Σ_b π(b|S') φ(S', b)
    for (std::size_t k = 0; k < phi_next.size(); ++k) {
      const Index row = state_action_index(phi_next.index(k), 0, A);
      const Real x = correction * phi_next.value(k);
      for (Index b = 0; b < A; ++b) tw_.add_theta(row + b, -x * target_next[b]);
    }
  }
  const Real w_correction = params_.alpha_w * w_phi;
  if (w_correction != 0) tw_.add_w_scaled(phi, A, action, -w_correction);
  return delta;
}

void GQLambda::set_weights(std::span<const Real> theta) {
  require_size("GQLambda::set_weights", "weights", theta.size(), tw_.memory());
  tw_.set_theta(theta);
}

}  // namespace horde
