#include "core/learners/greedy_gq.h"

#include <string_view>

#include "core/check.h"
#include "core/learners/checks.h"
#include "core/learners/interleaved.h"
#include "core/policies/argmax.h"

namespace horde {
namespace {

constexpr std::string_view kWhere = "GreedyGQ";

const GreedyGQParams& validated(const GreedyGQParams& p) {
  require_state_action_memory(kWhere, p.state_memory, p.actions);
  require_positive(kWhere, "alpha_theta", p.alpha_theta);
  require_non_negative(kWhere, "alpha_w", p.alpha_w);
  validate(kWhere, p.trace);
  return p;
}

}  // namespace

GreedyGQ::GreedyGQ(const GreedyGQParams& params)
    : params_(validated(params)),
      tw_(static_cast<std::size_t>(params.state_memory) * params.actions, params.alpha_theta, params.alpha_w, true,
          params.trace),
      q_(params.actions, Real(0)) {}

void GreedyGQ::start_episode() { tw_.start_episode(); }

Real GreedyGQ::predict(const SparseVector& phi, Index action) const noexcept {
  Real sum = 0;
  for (std::size_t k = 0; k < phi.size(); ++k)
    sum += phi.value(k) * tw_.theta_at(state_action_index(phi.index(k), action, params_.actions));
  return sum;
}

void GreedyGQ::action_values(const SparseVector& phi, std::span<Real> out) const noexcept {
  tw_.flush_rows(phi, params_.actions);  // logically const: applies deferred updates
  horde::action_values(tw_.theta(), phi, params_.actions, out.data());
}

Index GreedyGQ::greedy_action(const SparseVector& phi) const {
  constexpr Index kOnStack = 64;  // enough for any discrete action set we use; larger ones allocate
  Real on_stack[kOnStack];
  std::vector<Real> on_heap(params_.actions > kOnStack ? params_.actions : 0);
  Real* q = params_.actions > kOnStack ? on_heap.data() : on_stack;
  action_values(phi, std::span<Real>(q, params_.actions));
  return argmax_lowest(q, params_.actions);
}

Real GreedyGQ::update(const SparseVector& phi, Index action, Real behaviour_prob, const SparseVector& phi_next,
                      const Transition& t) {
  constexpr std::string_view where = "GreedyGQ::update";
  const Index A = params_.actions;
  if (!transition_is_valid(t)) check_transition(where, t);
  require_action(where, action, A);
  require_behaviour_probability(where, behaviour_prob);
  require_indices_below(where, "phi", phi, params_.state_memory);
  const bool bootstrap = t.gamma_next != 0;
  if (bootstrap) require_indices_below(where, "phi_next", phi_next, params_.state_memory);

  tw_.prefetch(phi, A, action);  // for add_scaled_and_dot below, after the two row passes
  // A* at S_t and θᵀφ(S_t, A_t) from one pass over the A contiguous weights of each feature.
  tw_.flush_rows(phi, A);
  horde::action_values(tw_.theta(), phi, A, q_.data());
  greedy_ = argmax_lowest(q_.data(), A);
  const Real q = q_[action];
  rho_ = action == greedy_ ? 1 / behaviour_prob : Real(0);
  // A*' at S_{t+1}, with θ before this step's update: φ̂' = φ(S', A*').
  Index greedy_next = 0;
  Real q_next = 0;
  if (bootstrap) {
    tw_.flush_rows(phi_next, A);
    horde::action_values(tw_.theta(), phi_next, A, q_.data());
    greedy_next = argmax_lowest(q_.data(), A);
    q_next = q_[greedy_next];
  }
  const Real delta = t.reward + (1 - t.gamma_next) * t.z + t.gamma_next * q_next - q;
  // e = Iφ(S,A) + γλρe: ρ = 0 (a non-greedy action) clears the trace. The same pass reads
  // wᵀφ(S,A) before this step's update.
  tw_.decay(t.gamma * t.lambda * rho_);
  Real w_phi = 0;
  tw_.add_scaled_and_dot(phi, A, action, t.interest, &w_phi);
  tw_.settle();
  const Real ew = tw_.trace_dot_w();  // new e, old w
  tw_.update(delta);                  // the δe parts of θ and w, deferred
  const Real correction = params_.alpha_theta * t.gamma_next * (1 - t.lambda_next) * ew;
  if (bootstrap && correction != 0) tw_.add_theta_scaled(phi_next, A, greedy_next, -correction);
  const Real w_correction = params_.alpha_w * w_phi;
  if (w_correction != 0) tw_.add_w_scaled(phi, A, action, -w_correction);
  // Applied at once: the next step reads whole rows of θ at S and S' (3·|φ| rows of A weights,
  // each checked entry by entry when updates are pending), while the trace, cut whenever a
  // non-greedy action is taken, holds a few hundred entries: one pass over it is cheaper.
  tw_.flush_all();
  return delta;
}

void GreedyGQ::set_weights(std::span<const Real> theta) {
  require_size("GreedyGQ::set_weights", "weights", theta.size(), tw_.memory());
  tw_.set_theta(theta);
}

}  // namespace horde
