// A bank of linear prediction demons (TD(λ), GTD(λ), emphatic TD(λ)) that share one feature
// map. Weights are stored feature-major: row i holds the weights of all D demons side by
// side (float32 in the product build), so one pass over the active features and the trace
// entries updates every demon with contiguous, vectorisable inner loops. Demons are sorted
// by trace column: the demons of column k are the contiguous range [first[k], first[k+1]).
// The equations are exactly those of the per-demon reference learners in core/learners/
// (ALGORITHMS.md); tests run the same stream through both and compare every prediction.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "core/banks/shared_trace.h"
#include "core/banks/zeroed_array.h"
#include "core/learners/trace_params.h"
#include "core/real.h"
#include "core/sparse_vector.h"

namespace horde {

enum class PredictionKind {
  td,       // on-policy TD(λ): e = γλe + Iφ (ρ taken as given: 1 for on-policy columns)
  gtd,      // GTD(λ): e = ρ(Iφ + γλe) with the gradient correction through w
  emphatic, // emphatic TD(λ): e = ρ(γλe + Mφ), M from the follow-on trace F
};

struct PredictionBankParams {
  PredictionKind kind = PredictionKind::gtd;  // learner kind shared by every demon of the bank
  std::size_t memory = 0;                     // rows (features) of the shared feature map (>= 1)
  std::vector<std::size_t> column_sizes;      // demons per trace column; D = sum, K = size (each >= 1)
  std::vector<Real> alpha;                    // per demon: step size of v (> 0)
  std::vector<Real> alpha_w;                  // per demon: step size of w (>= 0; gtd only, may be empty otherwise)
  TraceParams trace;                          // cap, threshold and kind of the shared trace
};

// The per-step scalars of one trace column (shared by all its demons).
struct ColumnStep {
  Real rho = 1;          // π(A_t|S_t)/π_b(A_t|S_t)
  Real interest = 1;     // I(S_t)
  Real gamma = 1;        // γ(S_t)
  Real lambda = 0;       // λ(S_t)
  Real gamma_next = 1;   // γ(S_{t+1}); 0 at termination
  Real lambda_next = 0;  // λ(S_{t+1})
};

class PredictionBank {
 public:
  explicit PredictionBank(const PredictionBankParams& params);  // InvalidParameter on bad params

  std::size_t demons() const noexcept { return demons_; }                   // D
  std::size_t columns() const noexcept { return first_.size() - 1; }        // K
  std::size_t column_of(std::size_t d) const noexcept { return column_[d]; }
  std::size_t memory() const noexcept { return memory_; }
  PredictionKind kind() const noexcept { return params_.kind; }

  void start_episode() noexcept;  // clears the trace (and the emphatic follow-on state)
  // One whole step for every demon: update_trace, then update_demons over [0, D).
  void update(const SparseVector& phi, const SparseVector& phi_next, const ColumnStep* steps,
              const Real* reward, const Real* z);
  // Phase 1 (once per step, serial): the shared trace recursion of every column.
  void update_trace(const SparseVector& phi, const ColumnStep* steps);
  // Phase 2 for demons [d0, d1): δ and the weight updates. Disjoint ranges may run in parallel.
  void update_demons(std::size_t d0, std::size_t d1, const SparseVector& phi, const SparseVector& phi_next,
                     const ColumnStep* steps, const Real* reward, const Real* z);

  void predict(const SparseVector& phi, Real* out) const noexcept;  // out[d] = v_dᵀφ for every demon
  Real predict(const SparseVector& phi, std::size_t d) const noexcept;  // v_dᵀφ for one demon
  Real weight(std::size_t i, std::size_t d) const noexcept { return v_[i * demons_ + d]; }  // v_d[i]
  Real correction_weight(std::size_t i, std::size_t d) const noexcept;                    // w_d[i] (0 unless gtd)
  std::span<const Real> last_delta() const noexcept { return delta_; }      // δ_d of the last update
  std::span<const Real> last_prediction() const noexcept { return pred_; }  // v_dᵀφ(S_t) before the last update
  const SharedTrace& trace() const noexcept { return trace_; }
  std::size_t resident_bytes() const;  // weight memory actually backed by pages

 private:
  void sum_rows(const ZeroedArray<Real>& m, const SparseVector& phi, std::size_t d0, std::size_t d1,
                Real* out) const noexcept;  // out[d] = Σ_i φ_i m[i, d] for d in [d0, d1)

  PredictionBankParams params_;
  std::size_t memory_;
  std::size_t demons_;
  std::vector<std::size_t> first_;   // K+1 boundaries of the column ranges
  std::vector<std::size_t> column_;  // demon -> column
  ZeroedArray<Real> v_;              // value weights, row i at i*D
  ZeroedArray<Real> w_;              // correction weights (gtd only)
  SharedTrace trace_;
  // Per-step scratch, sized at construction (no allocation per step).
  std::vector<Real> pred_, pred_next_, delta_, ew_, wphi_, scaled_v_, scaled_w_;
  std::vector<Real> decay_, add_;           // per column, for the trace recursion
  std::vector<Real> follow_on_, rho_prev_;  // emphatic: F and ρ_{t-1} per column
};

}  // namespace horde
