// Off-PAC, the paper's Algorithm 2 (Degris, White & Sutton 2012), exactly ALGORITHMS.md:
//   π(a|s) = exp(uᵀψ(s,a)) / Σ_b exp(uᵀψ(s,b))       (computed stably: max preference subtracted)
//   ρ = π(A|S)/π_b(A|S)                                (π with u before this step's update)
//   critic: GTD(λ) on φ(s) with this ρ, giving δ       (see gtd_lambda.h; interest I applies here)
//   ∇log π(A|S) = ψ(S,A) − Σ_b π(b|S)ψ(S,b)
//   eᵘ = ρ(∇log π(A|S) + d·eᵘ),  u += α_u δ eᵘ
// ψ(s,a) uses the interleaved layout over the actor's own state features (weight i·A + a).
// Actor trace decay d (ActorTraceDecay): γ(S_t)λ(S_t) by default, as in the critic; the
// paper's Algorithm 2 writes γ(S_t)λ(S_{t+1}); RLLib uses λ alone. λ is the transition's
// unless actor_lambda is set. Transition::rho is ignored: ρ is computed here.
// Weights are updated along the trace lazily (traced_weights.h): a step costs O(|features|)
// plus the trace's evictions, not O(|e|); const reads may apply deferred updates internally
// (logically const), so one learner must not be used from two threads at once.
#pragma once

#include <optional>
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

enum class ActorTraceDecay {
  gamma_lambda,       // d = γ(S_t)·λ(S_t): the critic's decay (default)
  gamma_lambda_next,  // d = γ(S_t)·λ(S_{t+1}): the paper's Algorithm 2 as printed
  lambda_only,        // d = λ(S_t): RLLib's OffPAC
};

struct OffPACParams {
  Index critic_memory = 0;       // size of v and w; critic feature indices below it (>= 1)
  Index actor_state_memory = 0;  // M_s of the actor's state features (>= 1); u holds M_s·A weights (< 2^31)
  Index actions = 0;             // A (>= 1)
  Real alpha_v = 0;              // critic step size (> 0, finite); paper: 0.01 / active features
  Real alpha_w = 0;              // critic correction step size (>= 0, finite); paper: 0.0001·α_v
  Real alpha_u = 0;              // actor step size (> 0, finite); paper: 0.001 / active features
  TraceParams critic_trace;      // eᵛ (paper cap: 2000)
  TraceParams actor_trace;       // eᵘ (paper cap: 2000)
  ActorTraceDecay actor_decay = ActorTraceDecay::gamma_lambda;  // see above
  std::optional<Real> actor_lambda;  // a constant actor λ in [0, 1]; unset: the transition's λ
};

class OffPAC {
 public:
  explicit OffPAC(const OffPACParams& params);  // InvalidParameter on a bad parameter; v = w = u = 0

  void start_episode();                                          // clears both traces
  Real predict(const SparseVector& phi) const noexcept;          // critic vᵀφ(s)
  void preferences(const SparseVector& psi, std::span<Real> out) const;  // out[a] = uᵀψ(s, a), size A
  void policy(const SparseVector& psi, std::span<Real> out) const;       // out[a] = π(a|s), size A
  // One step: phi, phi_next = critic features φ(S_t), φ(S_{t+1}); psi = actor state features
  // at S_t; action = A_t; behaviour_prob = π_b(A_t|S_t) in (0, 1]; returns the critic's δ.
  // InvalidParameter if action >= A, behaviour_prob is not in (0, 1] or t is out of domain.
  Real update(const SparseVector& phi, const SparseVector& phi_next, const SparseVector& psi, Index action,
              Real behaviour_prob, const Transition& t);

  Real last_rho() const noexcept { return rho_; }  // ρ of the last update
  Index actions() const noexcept { return params_.actions; }
  std::span<const Real> critic_weights() const { return critic_.theta_span(); }  // v (applies deferred updates)
  std::span<const Real> correction_weights() const { return critic_.w_span(); }  // w (likewise)
  std::span<const Real> actor_weights() const { return actor_.theta_span(); }    // u (interleaved layout; likewise)
  void set_actor_weights(std::span<const Real> u);                               // u = u (size M_s·A)
  void set_critic_weights(std::span<const Real> v) { critic_.set_theta(v); }     // v = v (size critic memory)
  const LazyTrace& critic_trace() const noexcept { return critic_.trace(); }     // eᵛ after the last update
  const LazyTrace& actor_trace() const noexcept { return actor_.trace(); }       // eᵘ after the last update
  const OffPACParams& params() const noexcept { return params_; }
  // Parameter sharing (traced_weights.h): v, w and u become owner's (a learner built with the
  // same parameters, else std::invalid_argument); this one keeps its own trace. Learners that
  // share take turns: begin_turn() before one (sums over w recomputed from the weights the
  // others changed), end_turn() after (nothing of it left pending).
  void share_weights_of(const OffPAC& owner);
  void begin_turn();  // also forgets the cached preferences: u may have changed
  void end_turn();

 private:
  Real actor_decay(const Transition& t) const noexcept;  // d of the actor trace for this step
  Real critic_step(const SparseVector& phi, const SparseVector& phi_next, const Transition& t);  // GTD(λ), δ
  void actor_step(const SparseVector& psi, Index action, Real delta, const Transition& t);

  OffPACParams params_;
  TracedWeights critic_;     // v, w and eᵛ, with deferred trace updates
  TracedWeights actor_;      // u and eᵘ, likewise
  std::vector<Real> pi_;        // π(·|S_t), A entries (scratch, no allocation per step)
  std::vector<Real> gradient_;  // [b = A] − π(b|S_t) for each action b: ∇log π per unit of ψ (scratch)
  Real rho_ = 0;

  // The last preferences() (or policy()) answer, for an update() that follows with the same ψ
  // while u is unchanged, as in an agent's act-then-learn step: its 12·|ψ| row reads are then
  // done once, not twice. Derived state: not saved; anything that changes u drops it.
  struct CachedPreferences {
    SparseVector psi;               // ψ as given
    std::vector<Real> preferences;  // uᵀψ(s, a), A entries
    bool valid = false;
  };
  mutable CachedPreferences cached_;

 public:
  // Checkpoints (learner_state.cpp): load() into an object built with the same parameters.
  void save(StateWriter& out) const;
  void load(StateReader& in);

 private:
  template <class Self, class Archive>
  static void fields(Self& self, Archive& archive);  // the members save() and load() move
};

}  // namespace horde
