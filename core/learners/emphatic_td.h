// Emphatic TD(λ) (Sutton, Mahmood & White 2016), off-policy state-value prediction:
//   F_t = ρ_{t−1}γ_t F_{t−1} + I_t        (follow-on trace; F_{−1} = 0 at episode start)
//   M_t = λ_t I_t + (1−λ_t) F_t           (emphasis)
//   e_t = ρ_t(γ_t λ_t e_{t−1} + M_t φ_t)
//   δ_t = r' + (1−γ')z' + γ' θᵀφ' − θᵀφ,  θ += α δ e
// with γ_t = t.gamma, λ_t = t.lambda, I_t = t.interest, ρ_t = t.rho.
// Weights are updated along the trace lazily (traced_weights.h): a step costs O(|features|)
// plus the trace's evictions, not O(|e|); const reads may apply deferred updates internally
// (logically const), so one learner must not be used from two threads at once.
#pragma once

#include <span>
#include <vector>

#include "core/learners/lazy_trace.h"
#include "core/learners/trace_params.h"
#include "core/learners/traced_weights.h"
#include "core/learners/transition.h"
#include "core/real.h"
#include "core/sparse_vector.h"

namespace horde {

struct EmphaticTDParams {
  Index memory = 0;   // number of weights (>= 1)
  Real alpha = 0;     // step size α (> 0, finite)
  TraceParams trace;  // cap, threshold, kind of e
};

class EmphaticTD {
 public:
  explicit EmphaticTD(const EmphaticTDParams& params);  // InvalidParameter on a bad parameter; θ = 0

  void start_episode();                                   // clears the trace and F, forgets ρ_{t−1}
  Real predict(const SparseVector& phi) const noexcept;   // θᵀφ
  // One step with phi = φ(S_t), phi_next = φ(S_{t+1}), t.rho = ρ_t; returns δ.
  Real update(const SparseVector& phi, const SparseVector& phi_next, const Transition& t);

  Real followon() const noexcept { return followon_; }  // F_t of the last update
  Real emphasis() const noexcept { return emphasis_; }  // M_t of the last update
  std::span<const Real> weights() const { return theta_.theta_span(); }  // θ (applies deferred updates: O(|e|))
  void set_weights(std::span<const Real> theta);                         // θ = theta (size memory)
  const LazyTrace& trace() const noexcept { return theta_.trace(); }     // e after the last update
  const EmphaticTDParams& params() const noexcept { return params_; }

 private:
  EmphaticTDParams params_;
  TracedWeights theta_;      // θ and e, with deferred trace updates
  Real followon_ = 0;        // F_{t−1} before an update, F_t after
  Real emphasis_ = 0;        // M_t
  Real previous_rho_ = 0;    // ρ_{t−1} (0 at episode start: F_{−1} = 0 anyway)
};

}  // namespace horde
