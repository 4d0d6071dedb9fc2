// GQ(λ), off-policy action-value prediction for any target policy π, exactly ALGORITHMS.md:
//   φ̄' = Σ_b π(b|S') φ(S', b)
//   δ  = r' + (1−γ')z' + γ' θᵀφ̄' − θᵀφ(S,A)
//   e  = Iφ(S,A) + γλρe
//   θ += α_θ(δe − γ'(1−λ')(wᵀe)φ̄')
//   w += α_w(δe − (wᵀφ(S,A))φ(S,A))
// State-action features use the interleaved layout of core/features/action_features.h:
// state feature i under action a is weight i·A + a, so the A values of a feature are
// contiguous. The caller passes state features φ(s) (indices below state_memory).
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

class StateReader;  // core/horde/state_archive.h
class StateWriter;

struct GQLambdaParams {
  Index state_memory = 0;  // M_s: state feature indices are below it (>= 1)
  Index actions = 0;       // A (>= 1); weights hold M_s·A entries (< 2^31)
  Real alpha_theta = 0;    // step size of θ (> 0, finite)
  Real alpha_w = 0;        // step size of w (>= 0, finite)
  TraceParams trace;       // cap, threshold, kind of e (over the M_s·A state-action weights)
};

class GQLambda {
 public:
  explicit GQLambda(const GQLambdaParams& params);  // InvalidParameter on a bad parameter; θ = w = 0

  void start_episode();                                               // clears the trace
  Real predict(const SparseVector& phi, Index action) const noexcept; // θᵀφ(s, a)
  void action_values(const SparseVector& phi, std::span<Real> out) const noexcept;  // out[a] = θᵀφ(s, a), out.size() = A
  // One step: phi = φ(S_t), action = A_t, target_next[b] = π(b|S_{t+1}) (size A, unused
  // when t.gamma_next = 0), phi_next = φ(S_{t+1}), t.rho = π(A_t|S_t)/π_b(A_t|S_t); returns δ.
  // InvalidParameter if action >= A, target_next has the wrong size or t is out of domain.
  Real update(const SparseVector& phi, Index action, std::span<const Real> target_next,
              const SparseVector& phi_next, const Transition& t);

  Index actions() const noexcept { return params_.actions; }
  Index memory() const noexcept { return params_.state_memory * params_.actions; }  // M_s·A
  std::span<const Real> weights() const { return tw_.theta_span(); }         // θ (interleaved; applies deferred updates)
  std::span<const Real> correction_weights() const { return tw_.w_span(); }  // w (likewise)
  void set_weights(std::span<const Real> theta);                             // θ = theta (size memory())
  const LazyTrace& trace() const noexcept { return tw_.trace(); }            // e after the last update
  // Parameter sharing (traced_weights.h): the weights become owner's (a learner built with the
  // same parameters, else std::invalid_argument); this one keeps its own trace. Learners that
  // share take turns: begin_turn() before one (sums over w recomputed from the weights the
  // others changed), end_turn() after (nothing of it left pending).
  void share_weights_of(const GQLambda& owner) { tw_.share_weights_of(owner.tw_); }
  void begin_turn() { tw_.recompute_sums(); }
  void end_turn() { tw_.flush_all(); }
  const GQLambdaParams& params() const noexcept { return params_; }

 private:
  GQLambdaParams params_;
  TracedWeights tw_;  // θ, w and e over the state-action weights, with deferred trace updates

 public:
  // Checkpoints (learner_state.cpp): load() into an object built with the same parameters.
  void save(StateWriter& out) const;
  void load(StateReader& in);

 private:
  template <class Self, class Archive>
  static void fields(Self& self, Archive& archive);  // the members save() and load() move
};

}  // namespace horde
