// GTD(λ), off-policy state-value prediction (and the Off-PAC critic), exactly ALGORITHMS.md:
//   δ = r' + (1−γ')z' + γ' vᵀφ' − vᵀφ
//   e = ρ(Iφ + γλe)
//   v += α_v(δe − γ'(1−λ')(eᵀw)φ')
//   w += α_w(δe − (wᵀφ)φ)
// eᵀw and wᵀφ use w before this step's update (eᵀw is kept incrementally).
// Weights are updated along the trace lazily (traced_weights.h): a step costs O(|features|)
// plus the trace's evictions, not O(|e|). The runtime runs GTD(λ) demons in prediction banks
// (core/banks/); this learner is their per-demon reference (tests/core/bank_comparison.h). Const
// reads may apply deferred updates internally (logically const), so one learner must not be used
// from two threads at once.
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

struct GTDLambdaParams {
  Index memory = 0;    // number of weights in v and in w (>= 1)
  Real alpha_v = 0;    // step size of v (> 0, finite)
  Real alpha_w = 0;    // step size of the correction weights w (>= 0, finite; 0 gives off-policy TD(λ))
  TraceParams trace;   // cap, threshold, kind of e
};

class GTDLambda {
 public:
  explicit GTDLambda(const GTDLambdaParams& params);  // InvalidParameter on a bad parameter; v = w = 0

  void start_episode();                                   // clears the trace
  Real predict(const SparseVector& phi) const noexcept;   // vᵀφ
  // One step with phi = φ(S_t), phi_next = φ(S_{t+1}) and t.rho = π(A_t|S_t)/π_b(A_t|S_t); returns δ.
  Real update(const SparseVector& phi, const SparseVector& phi_next, const Transition& t);

  std::span<const Real> weights() const { return vw_.theta_span(); }             // v (applies deferred updates: O(|e|))
  std::span<const Real> correction_weights() const { return vw_.w_span(); }      // w (likewise)
  void set_weights(std::span<const Real> v);                                     // v = v (size memory)
  const LazyTrace& trace() const noexcept { return vw_.trace(); }                // e after the last update
  const GTDLambdaParams& params() const noexcept { return params_; }

 private:
  GTDLambdaParams params_;
  TracedWeights vw_;  // v, w and e, with deferred trace updates
};

}  // namespace horde
