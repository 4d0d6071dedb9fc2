#include "core/learners/td_lambda.h"

#include <string_view>

#include "core/check.h"
#include "core/learners/checks.h"

namespace horde {
namespace {

constexpr std::string_view kWhere = "TDLambda";

const TDLambdaParams& validated(const TDLambdaParams& p) {
  require_at_least_one(kWhere, "memory", p.memory);
  require_positive(kWhere, "alpha", p.alpha);
  validate(kWhere, p.trace);
  return p;
}

}  // namespace

TDLambda::TDLambda(const TDLambdaParams& params)
    : params_(validated(params)), v_(params.memory, params.alpha, 0, false, params.trace) {}

void TDLambda::start_episode() { v_.start_episode(); }

Real TDLambda::predict(const SparseVector& phi) const noexcept {
  Real sum = 0;
  for (std::size_t k = 0; k < phi.size(); ++k) sum += phi.value(k) * v_.theta_at(phi.index(k));
  return sum;
}

Real TDLambda::update(const SparseVector& phi, const SparseVector& phi_next, const Transition& t) {
  constexpr std::string_view where = "TDLambda::update";
  if (!transition_is_valid(t)) check_transition(where, t);
  const bool bootstrap = t.gamma_next != 0;
  require_indices_below(where, "phi", phi, params_.memory);
  if (bootstrap) require_indices_below(where, "phi_next", phi_next, params_.memory);
  if (bootstrap) v_.prefetch(phi_next);  // read after the pass over φ
  v_.decay(t.gamma * t.lambda);  // e = γλe + Iφ, in the pass that reads vᵀφ
  const Real v_phi = v_.add_scaled_and_dot(phi, 1, 0, t.interest, nullptr);
  v_.settle();
  const Real v_next = bootstrap ? v_.dot(phi_next, 1, 0) : Real(0);
  const Real delta = t.reward + (1 - t.gamma_next) * t.z + t.gamma_next * v_next - v_phi;
  v_.update(delta);  // v += αδe
  return delta;
}

void TDLambda::set_weights(std::span<const Real> v) {
  require_size("TDLambda::set_weights", "weights", v.size(), v_.memory());
  v_.set_theta(v);
}

}  // namespace horde
