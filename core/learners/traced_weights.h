// The weights a learner updates along its eligibility trace: θ, optionally a gradient
// correction vector w (GTD(λ), GQ(λ), Greedy-GQ(λ), the Off-PAC critic), and the trace e,
// with the trace updates θ += a_θ·δ·e and w += a_w·δ·e deferred (see lazy_trace.h): a step
// costs O(|features|) instead of O(|trace|). Also keeps eᵀw up to date incrementally
// (E = Σ stored_k w_k and Q = Σ stored_k², exact again every kRefreshEvery steps), because
// GTD-style corrections need eᵀw every step.
//
// A step: decay(f); add_scaled_and_dot(φ, ...) (which also reads θᵀφ, wᵀφ) or add_row();
// settle(); trace_dot_w() (new e, old w); update(δ); then the direct corrections
// add_theta_scaled()/add_w_scaled(). Reads of θ: theta_at()/dot() (exact, no writes), or
// flush()/flush_rows() and then the raw theta() array (for contiguous row passes).
// Copies and moves are safe (nothing points back into the object).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/learners/lazy_trace.h"
#include "core/learners/trace_params.h"
#include "core/learners/weight_array.h"
#include "core/prefetch.h"
#include "core/real.h"
#include "core/sparse_vector.h"

namespace horde {

class StateReader;  // core/horde/state_archive.h
class StateWriter;

class TracedWeights {
 public:
  // memory weights in θ (and in w when with_correction); α_θ, α_w are the step sizes that
  // update(δ) applies along e. Parameters are validated by the learners.
  TracedWeights(std::size_t memory, Real alpha_theta, Real alpha_w, bool with_correction, const TraceParams& trace);

  void start_episode();                          // e = 0 (pending updates applied first)
  void flush(Index i) { Listener l = listener(); e_.flush(i, l); }  // θ_i (and w_i) exact in theta()/w() arrays
  // Every pending update applied now (O(|e|), one sequential pass); later flushes are free
  // until the next update(). Cheaper than lazy reads when the next step reads many rows of
  // weights and the trace is small or nearly all read anyway (Greedy-GQ, Off-PAC's actor).
  void flush_all() {
    WeightsOnly l{theta_.data(), with_correction_ ? w_.data() : nullptr, alpha_theta_, alpha_w_};
    e_.flush_all(l);
  }
  void flush_rows(const SparseVector& phi, Index actions) const;  // flush(i·A + b) for every index i of phi and b < A
  // The bulk operations below work on the weights i·stride + offset for the indices i of phi
  // (stride 1, offset 0: phi itself; stride A, offset a: φ(s, a) in the interleaved layout).
  // Indices must be in range (the learners check them before a step changes anything).
  // e += c·φ, returning θᵀφ with θ as before (and *w_dot = wᵀφ when given): one pass that
  // flushes, reads and adds. Call between decay() and settle().
  Real add_scaled_and_dot(const SparseVector& phi, Index stride, Index offset, Real c, Real* w_dot);
  Real dot(const SparseVector& phi, Index stride, Index offset) const;  // θᵀφ, exact, without flushing
  // Starts loading θ_i, the trace slot and w_i of every weight i = index·stride + offset of
  // phi: what dot() and the next pass over the same weights read (GTD(λ): dot(phi', 1, 0),
  // then next step's add_scaled_and_dot; Greedy-GQ: the add at (S, A) after the row passes).
  // A feature new in phi misses the cache in all three arrays; issued early, the misses
  // overlap other work. (w_i alone costs GTD(λ) a quarter of its step when not prefetched.)
  void prefetch(const SparseVector& phi, Index stride = 1, Index offset = 0) const noexcept {
    const Index* idx = phi.indices();
    const std::size_t n = phi.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Index i = idx[k] * stride + offset;
      prefetch_for_read(theta_.data() + i);
      e_.prefetch(i);
    }
    if (with_correction_)
      for (std::size_t k = 0; k < n; ++k) prefetch_for_read(w_.data() + idx[k] * stride + offset);
  }
  // Starts loading the trace slots of the rows i·A .. i·A + A − 1 for the indices i of phi,
  // which an actor's add_gradient_rows reads first: issued a step's critic work ahead, a new
  // row's slots (a cache miss each) no longer stall that pass.
  void prefetch_trace_rows(const SparseVector& phi, Index actions) const noexcept {
    const Index* idx = phi.indices();
    for (std::size_t k = 0; k < phi.size(); ++k) e_.prefetch_row(idx[k] * actions, actions);
  }
  void add_theta_scaled(const SparseVector& phi, Index stride, Index offset, Real c) noexcept;  // θ += c·φ
  void add_w_scaled(const SparseVector& phi, Index stride, Index offset, Real c) noexcept;      // w += c·φ
  Real theta_at(Index i) const noexcept {        // exact θ_i without flushing
    return theta_[i] + static_cast<Real>(alpha_theta_ * e_.pending(i));
  }
  const Real* theta() const noexcept { return theta_.data(); }  // exact where flushed
  const Real* w() const noexcept { return w_.data(); }          // exact where flushed

  void decay(Real factor) { Listener l = listener(); e_.decay(factor, l); }  // e = factor·e
  void add(Index i, Real value);                 // e_i += value (or = value, replacing); keeps E, Q
  void add_row(Index first, Index count, const Real* values);  // add(first + b, values[b]) for b < count
  // add_row(rows_k.index·count, count, (c·rows_k.value)·g[b]) for every entry k of rows (an
  // actor's gradient rows; LazyTrace::add_gradient_rows, which stages no sure losers).
  void add_gradient_rows(const SparseVector& rows, Index count, Real c, const Real* g);
  void settle();                                 // threshold and cap
  Real trace_dot_w() const noexcept { return static_cast<Real>(static_cast<double>(e_.scale()) * e_dot_w_); }  // eᵀw
  void update(Real delta);                       // θ += α_θ δ e, w += α_w δ e (deferred); counts the step
  void add_theta(Index i, Real amount) noexcept { theta_[i] += amount; }  // θ_i += amount

  std::span<const Real> theta_span() const;      // θ, all pending updates applied (O(|e|) once)
  std::span<const Real> w_span() const;          // w, likewise
  void set_theta(std::span<const Real> theta);   // θ = theta (pending updates flushed first, then overwritten)
  const LazyTrace& trace() const noexcept { return e_; }
  std::size_t memory() const noexcept { return theta_.size(); }

  // Parameter sharing (weight_array.h): θ and w become owner's (same memory and correction,
  // else std::invalid_argument); this object keeps its own trace, E and Q. Call before the
  // first step. Several objects may then take turns on the weights: after a turn, flush_all()
  // (nothing of it stays pending); before one, recompute_sums() (E = eᵀw over the w the others
  // changed). Between two such calls only one object may touch the weights.
  void share_weights_of(const TracedWeights& owner);
  void recompute_sums() { refresh(); }  // every pending update applied; E and Q exact from the weights as they are

 private:
  static constexpr std::uint64_t kRefreshEvery = 1024;  // steps between exact recomputations of E, Q

  // Receives the deferred updates of e_ (see NoTraceListener).
  struct Listener {
    TracedWeights* owner;
    void flush(Index i, double pending) noexcept;
    void prefetch_flush(Index i) const noexcept {  // θ_i and w_i, soon flushed
      prefetch_for_read(owner->theta_.data() + i);
      if (owner->with_correction_) prefetch_for_read(owner->w_.data() + i);
    }
    void dropped(Index i, Real stored) noexcept;
    void rescaled(Real factor) noexcept;
    void cleared() noexcept;
  };
  // The part of Listener that LazyTrace::flush_all uses, with the pointers and step sizes
  // copied in, so that its loop keeps them in registers.
  struct WeightsOnly {
    Real* theta;
    Real* w;  // null without correction
    double alpha_theta, alpha_w;
    void flush(Index i, double pending) noexcept {
      theta[i] += static_cast<Real>(alpha_theta * pending);
      if (w) w[i] += static_cast<Real>(alpha_w * pending);
    }
  };
  // Listener without correction, for add_gradient_rows and settle(): flushes of θ alone, and
  // no bookkeeping of drops (Listener::dropped only keeps E and Q, which need w).
  struct UncorrectedListener {
    static constexpr bool kIgnoresDrops = true;
    Real* theta;
    double alpha_theta;
    void flush(Index i, double pending) noexcept { theta[i] += static_cast<Real>(alpha_theta * pending); }
    void dropped(Index, Real) noexcept {}
  };
  // add_scaled_and_dot's pass (LazyTrace::add_each, kept by value): the flushes and the sums,
  // with each pointer and step size held once.
  struct ThetaSum : UncorrectedListener {  // its flush of θ alone
    Real theta_phi = 0;  // θᵀφ
    void operator()(Index i, Real x, StoredChange) noexcept { theta_phi += x * theta[i]; }
  };
  struct CorrectedSums {
    Real* theta;
    Real* w;
    double alpha_theta, alpha_w;
    Real theta_phi = 0, w_phi = 0;       // θᵀφ, wᵀφ
    double e_dot_w = 0, squares = 0;     // changes of E and Q
    void flush(Index i, double pending) noexcept {
      theta[i] += static_cast<Real>(alpha_theta * pending);
      w[i] += static_cast<Real>(alpha_w * pending);
    }
    void operator()(Index i, Real x, StoredChange change) noexcept {
      theta_phi += x * theta[i];
      const Real wi = w[i];
      w_phi += x * wi;
      const double before = change.before, after = change.after;
      e_dot_w += (after - before) * wi;
      squares += after * after - before * before;
    }
  };
  void refresh() const;  // applies all pending updates and recomputes E and Q exactly
  // A listener for this object, made per call (not stored) so that copies and moves of a
  // learner stay correct.
  Listener listener() const noexcept { return Listener{const_cast<TracedWeights*>(this)}; }

  mutable WeightArray theta_;  // θ, lagging the truth by the pending updates (mutable: flushing is logically const)
  mutable WeightArray w_;      // w (empty without correction)
  mutable LazyTrace e_;
  double alpha_theta_;
  double alpha_w_;
  bool with_correction_;
  mutable double e_dot_w_ = 0;       // E = Σ stored_k w_k (true w)
  mutable double stored_squares_ = 0;  // Q = Σ stored_k²
  std::uint64_t steps_ = 0;

 public:
  // Checkpoints (learner_state.cpp): load() into an object built with the same parameters.
  void save(StateWriter& out) const;
  void load(StateReader& in);

 private:
  template <class Self, class Archive>
  static void fields(Self& self, Archive& archive);  // the members save() and load() move
};

inline void TracedWeights::Listener::flush(Index i, double pending) noexcept {
  TracedWeights& t = *owner;
  t.theta_[i] += static_cast<Real>(t.alpha_theta_ * pending);
  if (t.with_correction_) t.w_[i] += static_cast<Real>(t.alpha_w_ * pending);
}

inline void TracedWeights::Listener::dropped(Index i, Real stored) noexcept {
  TracedWeights& t = *owner;
  if (!t.with_correction_) return;
  t.e_dot_w_ -= static_cast<double>(stored) * t.w_[i];  // w_i is exact: flushed just before
  t.stored_squares_ -= static_cast<double>(stored) * stored;
}

inline void TracedWeights::Listener::rescaled(Real factor) noexcept {
  TracedWeights& t = *owner;
  t.e_dot_w_ *= factor;
  t.stored_squares_ *= static_cast<double>(factor) * factor;
}

inline void TracedWeights::Listener::cleared() noexcept {
  owner->e_dot_w_ = 0;
  owner->stored_squares_ = 0;
}

inline void TracedWeights::add(Index i, Real value) {
  Listener l = listener();
  const StoredChange c = e_.add(i, value, l);  // flushes i first: w_i is exact
  if (!with_correction_) return;
  e_dot_w_ += (static_cast<double>(c.after) - c.before) * w_[i];
  stored_squares_ += static_cast<double>(c.after) * c.after - static_cast<double>(c.before) * c.before;
}

inline void TracedWeights::add_row(Index first, Index count, const Real* values) {
  if (with_correction_) {  // E and Q need each change: entry by entry
    for (Index b = 0; b < count; ++b) add(first + b, values[b]);
    return;
  }
  Listener l = listener();
  e_.add_row(first, count, values, l);
}

inline void TracedWeights::add_gradient_rows(const SparseVector& rows, Index count, Real c, const Real* g) {
  if (with_correction_) {  // E and Q need each change: entry by entry
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const Real x = c * rows.value(k);
      for (Index b = 0; b < count; ++b) add(rows.index(k) * count + b, x * g[b]);
    }
    return;
  }
  UncorrectedListener l{theta_.data(), alpha_theta_};
  e_.add_gradient_rows(rows, count, c, g, l);
}

inline void TracedWeights::settle() {
  if (with_correction_) {
    Listener l = listener();
    e_.settle(l);
  } else {  // an actor: drops need no bookkeeping
    UncorrectedListener l{theta_.data(), alpha_theta_};
    e_.settle(l);
  }
}

inline void TracedWeights::flush_rows(const SparseVector& phi, Index actions) const {
  Listener l = listener();
  const Index* idx = phi.indices();
  const std::size_t n = phi.size();
  switch (actions) {  // the paper's 12 actions, and a few small counts, get a fixed-size row test
    case 3:
      for (std::size_t k = 0; k < n; ++k) e_.flush_row<3>(idx[k] * 3, l);
      return;
    case 4:
      for (std::size_t k = 0; k < n; ++k) e_.flush_row<4>(idx[k] * 4, l);
      return;
    case 8:
      for (std::size_t k = 0; k < n; ++k) e_.flush_row<8>(idx[k] * 8, l);
      return;
    case 12:
      for (std::size_t k = 0; k < n; ++k) e_.flush_row<12>(idx[k] * 12, l);
      return;
    default:
      for (std::size_t k = 0; k < n; ++k) e_.flush_row(idx[k] * actions, actions, l);
  }
}

inline Real TracedWeights::add_scaled_and_dot(const SparseVector& phi, Index stride, Index offset, Real c,
                                              Real* w_dot) {
  if (with_correction_) {
    const CorrectedSums sums =
        e_.add_each(phi, stride, offset, c, CorrectedSums{theta_.data(), w_.data(), alpha_theta_, alpha_w_});
    e_dot_w_ += sums.e_dot_w;
    stored_squares_ += sums.squares;
    if (w_dot) *w_dot = sums.w_phi;
    return sums.theta_phi;
  }
  if (w_dot) *w_dot = 0;
  return e_.add_each(phi, stride, offset, c, ThetaSum{{theta_.data(), alpha_theta_}}).theta_phi;
}

inline Real TracedWeights::dot(const SparseVector& phi, Index stride, Index offset) const {
  const Index* idx = phi.indices();
  const Real* val = phi.values();
  const Real* theta = theta_.data();
  const LazyTrace::PendingReader pending = e_.pending_reader();
  const double alpha_theta = alpha_theta_;
  const std::size_t n = phi.size();
  Real sum = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Index i = idx[k] * stride + offset;
    sum += val[k] * (theta[i] + static_cast<Real>(alpha_theta * pending(i)));
  }
  return sum;
}

inline void TracedWeights::add_theta_scaled(const SparseVector& phi, Index stride, Index offset, Real c) noexcept {
  const Index* idx = phi.indices();
  const Real* val = phi.values();
  for (std::size_t k = 0; k < phi.size(); ++k) theta_[idx[k] * stride + offset] += c * val[k];
}

inline void TracedWeights::add_w_scaled(const SparseVector& phi, Index stride, Index offset, Real c) noexcept {
  const Index* idx = phi.indices();
  const Real* val = phi.values();
  const std::size_t n = phi.size();
  Real* w = w_.data();
  double e_dot_w = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Index i = idx[k] * stride + offset;
    const Real amount = c * val[k];
    w[i] += amount;
    e_dot_w += static_cast<double>(e_.stored_at(i)) * amount;
  }
  e_dot_w_ += e_dot_w;
}

}  // namespace horde
