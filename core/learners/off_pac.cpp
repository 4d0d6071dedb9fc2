#include "core/learners/off_pac.h"

#include <algorithm>
#include <string_view>

#include "core/check.h"
#include "core/learners/checks.h"
#include "core/learners/interleaved.h"
#include "core/policies/gibbs_policy.h"

namespace horde {
namespace {

constexpr std::string_view kWhere = "OffPAC";

const OffPACParams& validated(const OffPACParams& p) {
  require_at_least_one(kWhere, "critic_memory", p.critic_memory);
  require_state_action_memory(kWhere, p.actor_state_memory, p.actions);
  require_positive(kWhere, "alpha_v", p.alpha_v);
  require_non_negative(kWhere, "alpha_w", p.alpha_w);
  require_positive(kWhere, "alpha_u", p.alpha_u);
  validate("OffPAC critic", p.critic_trace);
  validate("OffPAC actor", p.actor_trace);
  if (p.actor_lambda) require_in_range(kWhere, "actor_lambda", *p.actor_lambda, 0, 1);
  return p;
}

}  // namespace

OffPAC::OffPAC(const OffPACParams& params)
    : params_(validated(params)),
      critic_(params.critic_memory, params.alpha_v, params.alpha_w, true, params.critic_trace),
      actor_(static_cast<std::size_t>(params.actor_state_memory) * params.actions, params.alpha_u, 0, false,
             params.actor_trace),
      pi_(params.actions, Real(0)),
      gradient_(params.actions, Real(0)) {}

void OffPAC::start_episode() {
  critic_.start_episode();
  actor_.start_episode();
  cached_.valid = false;
}

Real OffPAC::predict(const SparseVector& phi) const noexcept {
  Real sum = 0;
  for (std::size_t k = 0; k < phi.size(); ++k) sum += phi.value(k) * critic_.theta_at(phi.index(k));
  return sum;
}

void OffPAC::preferences(const SparseVector& psi, std::span<Real> out) const {
  actor_.flush_rows(psi, params_.actions);  // logically const: applies deferred updates
  action_values(actor_.theta(), psi, params_.actions, out.data());
  if (cached_.psi.capacity() < psi.size()) cached_.psi = SparseVector(psi.size());  // rare: a longer ψ than before
  cached_.psi.copy_from(psi);
  cached_.preferences.assign(out.begin(), out.begin() + params_.actions);
  cached_.valid = true;
}

void OffPAC::policy(const SparseVector& psi, std::span<Real> out) const {
  preferences(psi, out);
  gibbs_probabilities(out.data(), params_.actions, Real(1), out.data());
}

Real OffPAC::actor_decay(const Transition& t) const noexcept {
  switch (params_.actor_decay) {
    case ActorTraceDecay::gamma_lambda:
      return t.gamma * params_.actor_lambda.value_or(t.lambda);
    case ActorTraceDecay::gamma_lambda_next:
      return t.gamma * params_.actor_lambda.value_or(t.lambda_next);
    case ActorTraceDecay::lambda_only:
      return params_.actor_lambda.value_or(t.lambda);
  }
  return 0;
}

Real OffPAC::update(const SparseVector& phi, const SparseVector& phi_next, const SparseVector& psi, Index action,
                    Real behaviour_prob, const Transition& t) {
  constexpr std::string_view where = "OffPAC::update";
  if (!transition_is_valid(t)) check_transition(where, t);
  require_action(where, action, params_.actions);
  require_behaviour_probability(where, behaviour_prob);
  require_indices_below(where, "phi", phi, params_.critic_memory);
  if (t.gamma_next != 0) require_indices_below(where, "phi_next", phi_next, params_.critic_memory);
  require_indices_below(where, "psi", psi, params_.actor_state_memory);
  actor_.prefetch_trace_rows(psi, params_.actions);  // read by actor_step, after the critic's work
  // π(·|S_t) with u before the update, from exact rows of u (or from the preferences the agent
  // has just asked for, when they are of this ψ and u has not changed since).
  if (cached_.valid && cached_.psi.same_entries(psi)) {
    std::copy(cached_.preferences.begin(), cached_.preferences.end(), pi_.begin());
  } else {
    actor_.flush_rows(psi, params_.actions);
    action_values(actor_.theta(), psi, params_.actions, pi_.data());
  }
  cached_.valid = false;  // the actor step below changes u
  gibbs_probabilities(pi_.data(), params_.actions, Real(1), pi_.data());
  rho_ = pi_[action] / behaviour_prob;
  const Real delta = critic_step(phi, phi_next, t);
  actor_step(psi, action, delta, t);
  return delta;
}

Real OffPAC::critic_step(const SparseVector& phi, const SparseVector& phi_next, const Transition& t) {
  // GTD(λ), as gtd_lambda.cpp, with this step's ρ.
  const bool bootstrap = t.gamma_next != 0;
  if (bootstrap) critic_.prefetch(phi_next);  // read after the pass over φ
  critic_.decay(rho_ * t.gamma * t.lambda);  // eᵛ = ρ(Iφ + γλeᵛ), in the pass that reads vᵀφ, wᵀφ
  Real w_phi = 0;
  const Real v_phi = critic_.add_scaled_and_dot(phi, 1, 0, rho_ * t.interest, &w_phi);
  critic_.settle();
  const Real v_next = bootstrap ? critic_.dot(phi_next, 1, 0) : Real(0);
  const Real delta = t.reward + (1 - t.gamma_next) * t.z + t.gamma_next * v_next - v_phi;
  const Real ew = critic_.trace_dot_w();
  critic_.update(delta);
  const Real correction = params_.alpha_v * t.gamma_next * (1 - t.lambda_next) * ew;
  if (correction != 0) critic_.add_theta_scaled(phi_next, 1, 0, -correction);
  const Real w_correction = params_.alpha_w * w_phi;
  if (w_correction != 0) critic_.add_w_scaled(phi, 1, 0, -w_correction);
  return delta;
}

void OffPAC::actor_step(const SparseVector& psi, Index action, Real delta, const Transition& t) {
  // eᵘ = ρ(∇log π(A|S) + d·eᵘ), ∇log π(A|S) = ψ(S,A) − Σ_b π(b|S)ψ(S,b): feature i with
  // value x contributes x([b = A] − π(b)) to weight i·A + b, for every action b.
  const Index A = params_.actions;
  actor_.decay(rho_ * actor_decay(t));
  if (rho_ != 0) {
    for (Index b = 0; b < A; ++b) gradient_[b] = (b == action ? Real(1) : Real(0)) - pi_[b];
    // Row k gets (ρ·ψ_k)·gradient_ at state_action_index(ψ_k.index, 0, A) = ψ_k.index·A.
    actor_.add_gradient_rows(psi, A, rho_, gradient_.data());
  }
  actor_.settle();
  actor_.update(delta);  // u += α_u δ eᵘ
  // Applied at once: next step reads and changes nearly every stored entry (its rows of ψ),
  // and one pass over the trace is cheaper than the per-entry checks of lazy reads.
  actor_.flush_all();
}

void OffPAC::share_weights_of(const OffPAC& owner) {
  critic_.share_weights_of(owner.critic_);
  actor_.share_weights_of(owner.actor_);
  cached_.valid = false;
}

void OffPAC::begin_turn() {
  critic_.recompute_sums();
  actor_.recompute_sums();
  cached_.valid = false;
}

void OffPAC::end_turn() {
  critic_.flush_all();
  actor_.flush_all();
}

void OffPAC::set_actor_weights(std::span<const Real> u) {
  require_size("OffPAC::set_actor_weights", "actor weights", u.size(), actor_.memory());
  cached_.valid = false;
  actor_.set_theta(u);
}

}  // namespace horde
