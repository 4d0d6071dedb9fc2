// A bank of linear prediction demons (TD(λ), GTD(λ), emphatic TD(λ)) that share one feature
// map. Weights are stored feature-major: row i holds the weights of all D demons side by
// side (float32 in the product build), so one pass over the active features and the trace
// entries updates every demon with contiguous, vectorisable inner loops. Demons are sorted
// by trace column: the demons of column k are the contiguous range [first[k], first[k+1]).
// The equations are exactly those of the per-demon reference learners in core/learners/
// (ALGORITHMS.md); tests run the same stream through both and compare every prediction.
//
// Two update schemes give the same numbers (to rounding):
//  - eager: every step adds αδe to every stored trace row (the textbook loop, banked);
//  - lazy (default): a trace row's weights lag behind. With e_k = c_k·ẽ (the trace's scale),
//    the step's update v += αδe adds α_d δ_d c_k·ẽ_i to row i, and ẽ_i is constant until the
//    trace reports the row (its value changes: it is in φ, falls below the threshold, is cut
//    by the cap or cleared; or it is kRing − 1 steps old). So the true weight is
//        v[i,d] = v̂[i,d] + ẽ_{i,k}·P_d(t_i),  P_d(h) = Σ_{s ≥ h} α_d δ_{d,s} c_{k,s},
//    where t_i is the step at which the row was last reported (synced) and P_d(h), the update
//    pending since step h, is kept for the steps that rows were synced at (at most kRing).
//    A step syncs only the reported rows, reads the other rows of φ, φ' through the formula,
//    and adds α_d δ_d c_k to each live P(h): O(reported rows + φ + kRing) rows per step, not
//    O(trace). GTD's w has the same form (pending sums of α_w δ c), and eᵀw is kept as
//    A_d = Σ_i ẽ_i w[i,d] over the true w: each step adds α_w δ c·Σ ẽ², changed rows add
//    (ẽ_after − ẽ_before)·w, the correction on φ adds ẽ·Δw (recomputed exactly every
//    kRecompute steps against rounding drift); then eᵀw = c_k·A_d.
// Memory: weights are ZeroedArrays, so only rows that features ever touch become resident;
// rows are padded to cache lines (and to whole pages when nearly a page: see row_stride).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/banks/line_aligned_vector.h"
#include "core/banks/shared_trace.h"
#include "core/banks/zeroed_array.h"
#include "core/learners/trace_params.h"
#include "core/real.h"
#include "core/sparse_vector.h"

namespace horde {

class StateReader;  // core/horde/state_archive.h
class StateWriter;

enum class PredictionKind {
  td,       // on-policy TD(λ): e = γλe + Iφ (ρ taken as given: 1 for on-policy columns)
  gtd,      // GTD(λ): e = ρ(Iφ + γλe) with the gradient correction through w
  emphatic, // emphatic TD(λ): e = ρ(γλe + Mφ), M from the follow-on trace F
};

// How a bank applies αδe (same results to rounding; see the file comment).
enum class BankUpdate {
  lazy,   // only rows whose trace value changes are touched (default)
  eager,  // every trace row, every step
};

struct PredictionBankParams {
  PredictionKind kind = PredictionKind::gtd;  // learner kind shared by every demon of the bank
  std::size_t memory = 0;                     // rows (features) of the shared feature map (>= 1)
  std::vector<std::size_t> column_sizes;      // demons per trace column; D = sum, K = size (each >= 1)
  std::vector<Real> alpha;                    // per demon: step size of v (> 0)
  std::vector<Real> alpha_w;                  // per demon: step size of w (>= 0; gtd only, may be empty otherwise)
  TraceParams trace;                          // cap, threshold and kind of every column's trace
  BankUpdate update = BankUpdate::lazy;       // update scheme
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
  BankUpdate update_scheme() const noexcept { return params_.update; }

  void start_episode() noexcept;  // clears the trace (and the emphatic follow-on state)
  // One whole step for every demon: update_trace, then update_demons over [0, D).
  void update(const SparseVector& phi, const SparseVector& phi_next, const ColumnStep* steps,
              const Real* reward, const Real* z);
  // Phase 1 (once per step, serial): the shared trace recursion of every column.
  void update_trace(const SparseVector& phi, const ColumnStep* steps);
  // Phase 2 for demons [d0, d1): δ and the weight updates. Disjoint ranges may run in parallel;
  // after each update_trace, the ranges must cover [0, D) exactly once.
  void update_demons(std::size_t d0, std::size_t d1, const SparseVector& phi, const SparseVector& phi_next,
                     const ColumnStep* steps, const Real* reward, const Real* z);
  // Where part `part` of `parts` near-equal demon ranges starts (part_begin(parts) = D), on a
  // cache-line boundary of the weight rows so that two threads never write one line.
  std::size_t part_begin(std::size_t part, std::size_t parts) const noexcept;

  // Reads between steps (not between the two phases of one):
  void predict(const SparseVector& phi, Real* out) const noexcept;  // out[d] = v_dᵀφ for every demon
  Real predict(const SparseVector& phi, std::size_t d) const noexcept;  // v_dᵀφ for one demon
  Real weight(std::size_t i, std::size_t d) const noexcept;             // v_d[i]
  Real correction_weight(std::size_t i, std::size_t d) const noexcept;  // w_d[i] (0 unless gtd)
  // v_d[i] = value, for starting weights: only while feature i has no trace entry (before the
  // first step or right after start_episode), else std::logic_error.
  void set_weight(std::size_t i, std::size_t d, Real value);
  std::span<const Real> last_delta() const noexcept { return delta_; }      // δ_d of the last update
  std::span<const Real> last_prediction() const noexcept { return pred_; }  // v_dᵀφ(S_t) before the last update
  const SharedTrace& trace() const noexcept { return trace_; }
  std::size_t resident_bytes() const;  // weight memory actually backed by pages (a sharing bank's: 0)

  // Parameter sharing: v and w become owner's (a bank built with the same parameters, else
  // std::invalid_argument; owner must outlive this bank), this bank keeping its own trace,
  // pending sums and A_d. Call before the first step. Banks that share take turns:
  // end_turn() after one applies every update of this bank that is still pending, so that the
  // shared v̂ and ŵ are the true weights; begin_turn() before one recomputes A_d = Σ ẽ w over
  // the w the other banks changed. Between the two only this bank may touch the weights.
  void share_weights_of(PredictionBank& owner);
  bool shares_weights() const noexcept { return v_.is_view(); }
  void begin_turn();
  void end_turn();
  // Checkpoints (bank_state.cpp): weights (only their touched pages), the trace, the lazy
  // scheme's pending sums; load() into a bank built with the same parameters.
  void save(StateWriter& out) const;
  void load(StateReader& in);

  static constexpr std::size_t kRing = 64;         // lazy: steps of pending sums kept (a power of two)
  static constexpr std::uint64_t kRecompute = 32;  // lazy GTD: A_d recomputed exactly every this many steps

 private:
  // out[d] = Σ_p φ_p m[i_p, d] for d in [d0, d1) (m as stored).
  void sum_rows(const ZeroedArray<Real>& m, const SparseVector& phi, std::size_t d0, std::size_t d1,
                Real* out) const noexcept;
  // out[d] += the same with the true (lazy) weights m̂ + ẽ·P(t_i), leaving out the entries p of φ
  // with skip[p] set (skip may be null).
  void sum_true_rows(const ZeroedArray<Real>& m, const LineAlignedVector<Real>& pending, const SparseVector& phi,
                     std::size_t d0, std::size_t d1, const std::uint8_t* skip, Real* out) const noexcept;
  Real true_weight(const ZeroedArray<Real>& m, const LineAlignedVector<Real>& pending, std::size_t i,
                   std::size_t d) const noexcept;  // m̂[i, d] plus its pending update
  void eager_demons(std::size_t d0, std::size_t d1, const SparseVector& phi, const SparseVector& phi_next,
                    const ColumnStep* steps, const Real* reward, const Real* z);
  void lazy_demons(std::size_t d0, std::size_t d1, const SparseVector& phi, const SparseVector& phi_next,
                   const ColumnStep* steps, const Real* reward, const Real* z);
  void lazy_bookkeeping();                       // phase 1: live slots and Σ ẽ² per column
  void rescale_pending(std::size_t d0, std::size_t d1);  // columns the trace renormalised
  // Rows the trace reported, synced; adds their share of vᵀφ and wᵀφ while they are in cache.
  void sync_reported_rows(std::size_t d0, std::size_t d1);
  // δ given: eᵀw, the pending sums, the GTD corrections (and A_d following w).
  void advance(std::size_t d0, std::size_t d1, const SparseVector& phi, const SparseVector& phi_next,
               const ColumnStep* steps);
  void recompute_correlations(std::size_t d0, std::size_t d1);  // A_d = Σ ẽ w exactly
  void flush() noexcept;                                  // every pending update into v̂, ŵ
  std::size_t ring_slot(std::uint64_t step) const noexcept { return step & (kRing - 1); }
  bool gtd() const noexcept { return params_.kind == PredictionKind::gtd; }
  bool lazy() const noexcept { return params_.update == BankUpdate::lazy; }
  template <class Self, class Archive>
  static void fields(Self& self, Archive& archive);  // the members save() and load() move

  PredictionBankParams params_;
  std::size_t memory_;
  std::size_t demons_;
  std::size_t stride_;               // floats from one weight row to the next (>= D, padded)
  std::vector<std::size_t> first_;   // K+1 boundaries of the column ranges
  std::vector<std::size_t> column_;  // demon -> column
  ZeroedArray<Real> v_;              // value weights (v̂ when lazy), row i at i*stride_
  ZeroedArray<Real> w_;              // correction weights (gtd only)
  SharedTrace trace_;
  // Per-step scratch, sized at construction (no allocation per step). The per-demon arrays are
  // line-aligned, so that threads writing disjoint part_begin ranges never share a cache line;
  // the per-column ones are written in phase 1 only (one thread).
  LineAlignedVector<Real> pred_, pred_next_, delta_, ew_, wphi_, scaled_v_, scaled_w_;
  std::vector<Real> decay_, add_;           // per column, for the trace recursion
  std::vector<Real> follow_on_, rho_prev_;  // emphatic: F and ρ_{t-1} per column
  // Lazy scheme state.
  LineAlignedVector<Real> pending_v_, pending_w_;  // P_d(h) of v and w at slot h·stride_ (kRing slots)
  LineAlignedVector<Real> corr_;                   // A_d = Σ ẽ w[i,d] (gtd)
  std::vector<Real> squares_;                      // per column: Σ ẽ² over the trace (gtd)
  std::vector<std::uint64_t> live_slots_;    // slots that rows refer to after this step (with now's)
  std::vector<std::uint64_t> used_slots_;    // slots that rows or reports refer to during this step
};

}  // namespace horde
