// The entries of GTD(λ)'s current feature vector P, held out of the trace's per-step
// bookkeeping, so that a step costs O(entries that change) instead of O(|φ|). In the paper's
// workload one in five of the 289 active features changes per step; the others stay, and for
// them every per-step change is the same function of a few scalars:
//  - while entry k stays in P its trace value grows by x_k·c_t each step (e = ρ(Iφ + γλe),
//    c_t = ρI), so its stored value (lazy_trace.h: e = scale·stored) is base_k + x_k·H with
//    H = Σ_t c_t/scale_t, one sum for all; the trace sees LazyTrace::kHeld;
//  - its pending update along e, Σ_t a_t·scale_t·stored_k(t), is base_k·(S − S_k) + x_k·(G − G_k)
//    with G = Σ_t a_t·scale_t·H_t; the gradient corrections on P (v −= κ·x, w −= μ·x) add up in
//    C = Σ κ and D = Σ μ: v_k and w_k are brought up to date only when k leaves P;
//  - vᵀP, wᵀP, Σ x·stored and Σ x² are sums kept up to date by the step's scalars and by the
//    entries that enter or leave, so that vᵀφ, wᵀφ, vᵀφ' and the changes of eᵀw and Σ stored²
//    (traced_weights.h) need no pass over φ.
// P moves to the next vector position by position (a tile coder keeps each tiling's tile at its
// position), so only positions whose index or value differ are visited (an index that moves to
// another position leaves there and enters here).
// What can be held: an accumulating trace, values > 0, no index twice, stored values >= 0 and
// c_t > 0. Then every held stored value is at least x_min·c_t/scale_t, the floor that decides
// whether the step is exact with P held:
//  - the cap: settle() is used only when its evictions stay below the floor's bin
//    (LazyTrace::evicts_only_below); the held entries sit in the top bin meanwhile;
//  - the threshold: an entry of P is never dead while the floor after the decay is above it
//    (survives_decay); entries that just entered are checked one by one at the next add();
//  - the trace's renormalisation by a power of two keeps them held (shifted()); its other
//    global operations (a reset of S, a flush) and eᵀw's exact refresh do not.
// Anything else, and every read from outside the step, first releases all (release_all): the
// learner then takes its ordinary path with exact weights and trace, and holds again at its
// next step.
// Numbers agree with the ordinary path to rounding, not to the bit (sums in double, in another
// order): tests/core/learners_reference_test.cpp (GTDLambdaHeld, double, 1e-9) and
// tests/core_f32/held_features_test.cpp (float) compare them with a plain implementation.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "core/real.h"
#include "core/sparse_vector.h"

namespace horde {

class TracedWeights;

class HeldFeatures {
 public:
  bool empty() const noexcept { return size_ == 0; }
  bool matches(const SparseVector& phi) const noexcept;  // P == phi, position by position, to the bit
  // P becomes phi (entries that leave released, new ones held). False, with nothing held, when
  // phi cannot be held (see the top of this file).
  bool hold(TracedWeights& tw, const SparseVector& phi);
  void release_all(TracedWeights& tw);  // nothing held: every weight, trace value and sum exact as in the ordinary path
  std::uint64_t held_steps() const noexcept { return held_steps_; }  // steps taken with P held (for tests and benchmarks)

  // No entry of P is dead after decay(factor): each got x·c/scale at the last add(), so none is
  // below the threshold as long as that floor is not. (Entries that entered since have their
  // own check in add().) Else an add() would have to restart some of them: release first.
  bool survives_decay(const TracedWeights& tw, Real factor) const noexcept;

  // After a decay() whose held_shift() was by (a power of two, not 1): the held stored values
  // and their marks of S follow the trace's shift (stored·by, (mark − S)/by, S = 0), exactly.
  void shifted(Real by, double sum_before) noexcept;

  // ---- one step of GTDLambda::update while held, in this order ----
  void prepare(const TracedWeights& tw, const SparseVector& next);  // finds the positions where next differs from P (no checks yet), prefetches them
  void add(TracedWeights& tw, Real c);     // e += c·P, after decay(): O(1), plus staging P's entries new to the trace
  bool settle_is_safe(const TracedWeights& tw) const noexcept;  // the cap evicts none of P's entries
  double theta_dot() const noexcept { return sums_.theta_p; }  // vᵀP (v as the learner's true weights)
  double w_dot() const noexcept { return sums_.w_p; }          // wᵀP
  // Whether prepare()'s next can be held (the same before, during or after settle()), and if
  // so vᵀnext into theta_next, reading only the positions that differ: one pass for both.
  bool next_is_holdable(const TracedWeights& tw, const SparseVector& next, double& theta_next);
  void updated(TracedWeights& tw, Real delta);  // after tw.update(δ): the sums follow v += α_v δ e, w += α_w δ e
  void correct_w(TracedWeights& tw, double amount);  // w −= amount·P
  bool move(TracedWeights& tw, const SparseVector& next);  // P becomes prepare()'s next; false when it could not (all released)
  void correct_theta(double amount);                 // v −= amount·P

 private:
  struct Entry {        // what a held position keeps besides its index and value
    double base;        // stored = base + x·H
    double s_mark;      // S, G, C, D when v_k and w_k were last brought up to date
    double g_mark;
    double c_mark;
    double d_mark;
    bool unborn;        // absent from the trace until the next add() stages it
    bool fresh;         // entered since the last add(), which applies the threshold to it as to an untouched entry
  };
  struct Sums {          // the sums over P kept up to date
    double theta_p = 0;  // vᵀP
    double w_p = 0;      // wᵀP
    double xs = 0;       // Σ x·stored
    double xx = 0;       // Σ x²
    Sums& operator+=(const Sums& o) noexcept {
      theta_p += o.theta_p;
      w_p += o.w_p;
      xs += o.xs;
      xx += o.xx;
      return *this;
    }
  };
  void reserve(std::size_t n);  // room for n positions (allocates only when P grows)
  // Position k released and left vacant; its terms taken out of sums.
  void leave(TracedWeights& tw, std::size_t k, Sums& sums);
  // Vacant position k holds (i, x), its terms added to sums; false if i cannot be held.
  bool enter(TracedWeights& tw, std::size_t k, Index i, Real x, Sums& sums);
  void bring_up_to_date(TracedWeights& tw, std::size_t k);       // v, w of position k exact, its marks now
  double along_e(const TracedWeights& tw, std::size_t k) const noexcept;  // k's pending update along e: base·(S − S_k) + x·(G − G_k)
  Real theta_change(const TracedWeights& tw, std::size_t k, double along) const noexcept;  // what v_k lags by, given along_e()
  double theta_of(const TracedWeights& tw, std::size_t k) const; // v of held position k, exact, without writing
  std::int32_t leaving_position(Index i) const noexcept;         // a position that holds i and leaves in the move, or -1
  void restart() noexcept;                                       // the sums and scalars of an empty P
  void recount_x_min() noexcept;                                 // x_min_ and x_min_count_ from P's values
  static constexpr Real kNoValue = std::numeric_limits<Real>::infinity();

  std::vector<Index> index_;        // P's indices by position
  std::vector<Real> x_;             // P's values (0: a vacant position during a move)
  std::vector<Entry> entry_;
  std::vector<std::uint32_t> changed_;  // positions where prepare()'s next differs from P: the first changed_count_
  std::size_t changed_count_ = 0;
  std::vector<std::int32_t> source_;    // per changed position: where its new index is held now (it leaves there), or -1
  std::vector<std::uint32_t> entered_;  // positions entered since the last add() (some may have left: not fresh)
  std::size_t size_ = 0;            // |P|
  std::size_t next_size_ = 0;       // |next| of prepare()
  double h_ = 0;                    // H = Σ c/scale
  double g_ = 0;                    // G = Σ a·scale·H
  double c_ = 0;                    // C = Σ κ (v's corrections on P)
  double d_ = 0;                    // D = Σ μ (w's corrections on P)
  Sums sums_;
  Real x_min_ = kNoValue;           // smallest value in P (kNoValue when empty)
  std::size_t x_min_count_ = 0;     // positions holding it
  double floor_ = kNoValue;         // x_min·c/scale of the last add(): no held stored value is below it
  std::uint64_t held_steps_ = 0;
};

}  // namespace horde
