// Greedy-GQ(λ), the paper's Algorithm 1 (the role-assignment control demon): GQ(λ) whose
// target policy is greedy with respect to θ itself:
//   A* = argmax_b θᵀφ(S,b), ties to the LOWEST action index (deterministic, no RNG)
//   φ̂' = φ(S', A*'),  A*' = argmax_b θᵀφ(S',b)   (θ before this step's update)
//   ρ = 1/π_b(A|S) if A = A*, else 0 (which cuts the trace)
//   δ = r' + (1−γ')z' + γ' θᵀφ̂' − θᵀφ(S,A)
//   e = Iφ(S,A) + γλρe
//   θ += α_θ(δe − γ'(1−λ')(wᵀe)φ̂')
//   w += α_w(δe − (wᵀφ(S,A))φ(S,A))
// Same interleaved state-action layout as GQLambda (weight i·A + a). Transition::rho is
// ignored: ρ is computed here from π_b(A|S).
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

struct GreedyGQParams {
  Index state_memory = 0;  // M_s: state feature indices are below it (>= 1)
  Index actions = 0;       // A (>= 1); weights hold M_s·A entries (< 2^31)
  Real alpha_theta = 0;    // step size of θ (> 0, finite); paper: 0.01 / active features
  Real alpha_w = 0;        // step size of w (>= 0, finite); paper: 0.001·α_θ
  TraceParams trace;       // cap, threshold, kind of e (paper cap: 2000)
};

class GreedyGQ {
 public:
  explicit GreedyGQ(const GreedyGQParams& params);  // InvalidParameter on a bad parameter; θ = w = 0

  void start_episode();                                                // clears the trace
  Real predict(const SparseVector& phi, Index action) const noexcept;  // θᵀφ(s, a)
  void action_values(const SparseVector& phi, std::span<Real> out) const noexcept;  // out[a] = θᵀφ(s, a), size A
  Index greedy_action(const SparseVector& phi) const;                  // argmax_a θᵀφ(s, a), ties to the lowest a (no allocation for A <= 64)
  // One step: phi = φ(S_t), action = A_t, behaviour_prob = π_b(A_t|S_t) in (0, 1],
  // phi_next = φ(S_{t+1}) (may be empty when t.gamma_next = 0); returns δ.
  // InvalidParameter if action >= A, behaviour_prob is not in (0, 1] or t is out of domain.
  Real update(const SparseVector& phi, Index action, Real behaviour_prob, const SparseVector& phi_next,
              const Transition& t);

  Real last_rho() const noexcept { return rho_; }                   // ρ of the last update (0 or 1/π_b)
  Index last_greedy_action() const noexcept { return greedy_; }     // A* at S_t of the last update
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
  void share_weights_of(const GreedyGQ& owner) { tw_.share_weights_of(owner.tw_); }
  void begin_turn() { tw_.recompute_sums(); }
  void end_turn() { tw_.flush_all(); }
  const GreedyGQParams& params() const noexcept { return params_; }

 private:
  GreedyGQParams params_;
  TracedWeights tw_;         // θ, w and e over the state-action weights, with deferred trace updates
  std::vector<Real> q_;      // action values at S_t or S_{t+1} (scratch, no allocation per step)
  Real rho_ = 0;             // ρ of the last update
  Index greedy_ = 0;         // A* at S_t of the last update

 public:
  // Checkpoints (learner_state.cpp): load() into an object built with the same parameters.
  void save(StateWriter& out) const;
  void load(StateReader& in);

 private:
  template <class Self, class Archive>
  static void fields(Self& self, Archive& archive);  // the members save() and load() move
};

}  // namespace horde
