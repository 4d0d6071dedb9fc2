// TD(λ), on-policy state-value prediction ("nexting"), exactly ALGORITHMS.md:
//   δ = r' + (1−γ')z' + γ' vᵀφ' − vᵀφ,   e = γλe + Iφ,   v += α δ e.
// Transition::rho is ignored (on-policy by definition; use GTD(λ) off-policy).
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

struct TDLambdaParams {
  Index memory = 0;   // number of weights (>= 1); feature indices must be below it
  Real alpha = 0;     // step size α (> 0, finite)
  TraceParams trace;  // cap, threshold, kind of e
};

class TDLambda {
 public:
  explicit TDLambda(const TDLambdaParams& params);  // InvalidParameter on a bad parameter; v = 0

  void start_episode();                                     // clears the trace
  Real predict(const SparseVector& phi) const noexcept;     // vᵀφ
  // One step S_t -> S_{t+1} with features phi = φ(S_t), phi_next = φ(S_{t+1}); returns δ.
  // InvalidParameter if a scalar of t is out of its domain (check_transition).
  Real update(const SparseVector& phi, const SparseVector& phi_next, const Transition& t);

  std::span<const Real> weights() const { return v_.theta_span(); }  // v (applies deferred updates: O(|e|))
  void set_weights(std::span<const Real> v);                         // v = v (size must be memory)
  const LazyTrace& trace() const noexcept { return v_.trace(); }     // e after the last update
  const TDLambdaParams& params() const noexcept { return params_; }

 private:
  TDLambdaParams params_;
  TracedWeights v_;  // v and e, with deferred trace updates
};

}  // namespace horde
