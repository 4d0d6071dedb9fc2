// The eligibility trace every solo learner uses: the same values as core/sparse_trace.h (decay,
// threshold drop, cap keeping the largest magnitudes, ties to the lower index), organised so that
// a learner's step costs O(active features), not O(trace entries). One concept per file:
//  - storage and deferred updates (lazy_trace_storage.h): e_i = scale·stored_i in packed arrays
//    with a slot table; θ += a·e is deferred through a running sum S and per-entry marks;
//  - the listener protocol (trace_listener.h): how the trace tells the learner to apply them;
//  - decay and renormalisation (lazy_trace_decay.h, .cpp): decay is O(1), on the scale;
//  - eviction and the cut (lazy_trace_cut.h, .cpp): new entries are staged until settle() knows
//    the cap's cut, located in a histogram of log-magnitudes (trace_bins.h, magnitude_counts.h).
// Semantics per step (decay(f); add(...)...; settle()), as SparseTrace::scale_and_add + cap:
// e = f·e, entries with |e_i| < threshold are dropped (an entry added in this step is kept
// until the next step, as SparseTrace keeps a fresh entry until its next decay), then the
// adds accumulate or replace, then if more than `cap` entries remain the smallest |e_i| go,
// ties broken by keeping the lower index. Checked against SparseTrace bit for bit where every
// operation is exact (tests/core/lazy_trace_test.cpp, tests/core_f32/lazy_trace_test.cpp).
#pragma once

#include <climits>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/learners/magnitude_counts.h"
#include "core/learners/trace_bins.h"
#include "core/learners/trace_listener.h"
#include "core/learners/trace_params.h"
#include "core/prefetch.h"
#include "core/real.h"
#include "core/sparse_vector.h"

namespace horde {

class StateReader;  // core/horde/state_archive.h
class StateWriter;

class LazyTrace {
 public:
  // memory: size of the weight vector it indexes (>= 1, < 2^30); params validated (InvalidParameter).
  LazyTrace(std::size_t memory, const TraceParams& params);

  // ---- one step: decay(f), add(...) any number of times, settle(), then accumulate(a) ----
  template <class L>
  void clear(L& listener);                            // e = 0, every pending update flushed first
  void clear() { NoTraceListener l; clear(l); }
  template <class L>
  void decay(Real factor, L& listener);               // e = factor·e in O(1); factor 0 clears
  void decay(Real factor) { NoTraceListener l; decay(factor, l); }
  template <class L>
  StoredChange add(Index i, Real value, L& listener); // e_i += value (accumulating) or = value (replacing)
  StoredChange add(Index i, Real value) { NoTraceListener l; return add(i, value, l); }
  void add(const SparseVector& phi, Real c);          // add(φ_k.index, c·φ_k.value) for each k, no listener
  // add(first + b, values[b]) for b < count: one contiguous row (an actor's A actions).
  template <class L>
  void add_row(Index first, Index count, const Real* values, L& listener);
  // The add_row calls of a Gibbs actor's gradient, ∇log π = x([b = A] − π_b): for every entry
  // k of rows, add_row(rows_k.index·actions, actions, (c·rows_k.value)·g[b]). Exactly what those
  // calls give (values, order of entries, evictions), but a fresh entry that settle()'s cap is
  // sure to evict is never staged (lazy_trace_cut.h). Their listener.dropped() comes here, not
  // in settle().
  template <class L>
  void add_gradient_rows(const SparseVector& rows, Index actions, Real c, const Real* g, L& listener);
  // The learners' fused pass: for each entry k of phi, i = index_k·stride + offset: flushes
  // i through pass.flush() (a listener's flush), calls pass(i, x_k, change) with its weights
  // exact and old (change: stored value before and after), having added c·x_k to e_i. With
  // c = 0 (accumulating) nothing is added and change is {stored, stored}. pass is taken and
  // returned by value, so that the pointers and sums it holds stay in registers through the
  // loop; one object for both roles, so that it holds each weight pointer once.
  template <class Pass>
  Pass add_each(const SparseVector& phi, Index stride, Index offset, Real c, Pass pass);
  template <class L>
  void settle(L& listener);                           // ends the adds: threshold and cap
  void settle() { NoTraceListener l; settle(l); }
  void accumulate(double a) noexcept {  // weights += a·α·e, deferred
    accumulated_ += a * static_cast<double>(scale_);
    if (a != 0) nothing_pending_ = false;
  }

  // ---- deferred updates ----
  template <class L>
  void flush(Index i, L& listener);   // applies entry i's pending update now (no-op when not stored)
  template <class L>
  void flush_row(Index first, Index count, L& listener);  // flush(first + b) for b < count (one contiguous row)
  template <Index kCount, class L>
  void flush_row(Index first, L& listener);               // the same with the row length known at compile time
  template <class L>
  void flush_all(L& listener);        // applies every pending update (O(entries))
  double pending(Index i) const noexcept;  // stored_i·(S − mark_i): θ_i(true) = θ_i + α·pending(i)
  // pending() with the arrays and S read once, for a loop over many indices that writes
  // nothing of the trace meanwhile (through the members, the compiler reloads them per index).
  struct PendingReader {
    const std::int32_t* slot;
    const Real* stored;
    const double* mark;
    double sum;
    double operator()(Index i) const noexcept;  // pending(i)
  };
  PendingReader pending_reader() const noexcept { return {slot_.data(), stored_.data(), mark_.data(), accumulated_}; }
  void prefetch(Index i) const noexcept { prefetch_for_read(slot_.data() + i); }  // i's slot, soon read
  void prefetch_row(Index first, Index count) const noexcept {  // the slots first .. first + count − 1 (count >= 1)
    prefetch(first);
    prefetch(first + count - 1);  // a row may end on the next cache line
  }

  // ---- reading e ----
  std::size_t size() const noexcept { return index_.size(); }       // stored entries (all live after settle())
  bool empty() const noexcept { return index_.empty(); }
  Real scale() const noexcept { return scale_; }                    // e_i = scale() · stored()[k]
  const Index* indices() const noexcept { return index_.data(); }   // stored indices, in no fixed order
  const Real* stored() const noexcept { return stored_.data(); }    // stored values (times scale() = e_i)
  Real stored_at(Index i) const noexcept;                           // stored value of i (0 when absent)
  Real value_at(Index i) const noexcept { return scale_ * stored_at(i); }  // e_i
  Real dot(const Real* weights) const noexcept;                     // eᵀweights
  // Calls f(index, e_index) for every stored entry (after settle()).
  template <class F>
  void for_each(F&& f) const {
    const std::size_t n = index_.size();
    for (std::size_t k = 0; k < n; ++k) f(index_[k], scale_ * stored_[k]);
  }

  std::size_t cap() const noexcept { return params_.cap; }
  Real threshold() const noexcept { return params_.threshold; }
  TraceKind kind() const noexcept { return params_.kind; }
  std::size_t memory() const noexcept { return slot_.size(); }
  std::uint64_t evictions() const noexcept { return evictions_; }  // entries dropped by the cap so far

  // Checkpoints (learner_state.cpp): load() into an object built with the same parameters.
  void save(StateWriter& out) const;
  void load(StateReader& in);

 private:
  template <class Self, class Archive>
  static void fields(Self& self, Archive& archive);  // the members save() and load() move

  // ---- storage and deferred updates (lazy_trace_storage.h, lazy_trace.cpp) ----
  static constexpr std::int32_t kAbsent = -1;        // slot_: not stored; <= -2: staged entry -2 - slot
  static constexpr std::int32_t kCounted = INT32_MIN; // slot_, inside add_gradient_rows: a row's first fresh slot, counted, not staged
  static int bin_of(Real stored) noexcept { return TraceHistogram::bin_of(stored); }  // the histogram's bin of a stored value
  void count(int bin, int delta) noexcept { histogram_.count(bin, delta); }           // histogram update
  // The packed arrays, the histogram, S and the step as one value: the step of add() for a
  // stored entry, written once. add() makes one per call; add_each keeps one in registers for
  // its whole loop (through the members, every store would make the compiler reload them).
  struct StoredArrays {
    Real* stored;
    double* mark;
    std::uint64_t* touched;
    TraceHistogram::Counter histogram;
    double sum;        // S
    std::uint64_t step;
    Real dead_below;
    bool replacing;
    template <class L>
    bool catch_up(std::size_t k, Index i, L& listener) const;  // entry k's pending update flushed; true if there was one
    void set(std::size_t k, Real old, Real updated) const noexcept;  // stored entry k: old -> updated, touched now, histogram kept
    // add(i, ·) for stored entry k with delta in stored units; caught_up |= its catch-up flushed.
    template <class L>
    StoredChange add(std::size_t k, Index i, Real delta, L& listener, bool& caught_up) const;
  };
  StoredArrays stored_arrays() noexcept {
    return {stored_.data(), mark_.data(), touched_.data(), histogram_.counter(), accumulated_, step_,
            dead_below_, params_.kind == TraceKind::replacing};
  }
  StoredChange add_unstored(Index i, std::int32_t pos, Real value, Real delta);  // add() for an absent or staged i
  template <bool kReplacing>
  StoredChange add_unstored_as(Index i, std::int32_t pos, Real value, Real delta);  // the same, the kind known
  // add_each's loop with the trace kind known, and with stride 1, offset 0 known when kUnitStride.
  template <bool kReplacing, bool kUnitStride, class Pass>
  Pass add_each_as(const SparseVector& phi, Index stride, Index offset, Real c, Pass pass);
  void stage(Index i, std::int32_t& slot, Real stored) {  // absent i (slot = slot_[i]) becomes a staged entry
    if (staged_count_ == staged_index_.size()) grow_staging(staged_count_ + 1);
    stage_at(i, slot, stored, staged_index_.data(), staged_value_.data(), staged_count_);
  }
  // stage()'s writes, into arrays with room for entry `count`, which then counts it: a pass that
  // made room first passes its own local count, which stays in a register.
  static void stage_at(Index i, std::int32_t& slot, Real stored, Index* index, Real* value, std::size_t& count) noexcept {
    slot = -2 - static_cast<std::int32_t>(count);
    index[count] = i;
    value[count] = stored;
    ++count;
  }
  void grow_staging(std::size_t room);  // staged arrays hold at least room entries (rare: beyond the initial room)
  // Stored entry k (index i) brought up to date: its pending update to the listener, its mark
  // set to S. Every flush of an entry that stays goes through here (and so clears
  // uniform_marks_); an entry that leaves only has its pending update applied.
  template <class L>
  void catch_up(std::size_t k, Index i, L& listener);
  template <class L>
  void add_to_row(Index i, std::int32_t& slot, Real value, L& listener);  // add_row's step for one entry (slot = slot_[i])
  // add(), not inlined: for the rare branch of a hot loop, whose registers it would otherwise crowd.
  template <class L>
  [[gnu::noinline]] void add_out_of_line(Index i, Real value, L& listener) { add(i, value, listener); }
  // add(i, value) for the stored entry at position k of an accumulating trace when nothing is
  // pending and entry k cannot be dead: the same result without add()'s checks (arrays: this
  // trace's stored_arrays(), made once for a loop of these).
  void add_to_live(const StoredArrays& arrays, std::size_t k, Real value) const noexcept;
  void remove_at(std::size_t position) noexcept;  // swap-remove, keeping slot_ and the histogram right
  void insert_staged(std::size_t k);               // staged entry k joins the packed arrays
  void clear_storage() noexcept;                   // empties everything (pending updates already flushed)
  void set_uniform_marks(double mark) noexcept {
    uniform_marks_ = true;
    uniform_mark_ = mark;
  }
  void note_mark(double mark) noexcept {  // one entry's mark was set to mark
    if (mark != uniform_mark_) uniform_marks_ = false;
  }

  TraceParams params_;
  std::vector<Index> index_;            // stored indices (packed)
  std::vector<Real> stored_;            // stored values, aligned with index_
  std::vector<double> mark_;            // S when each entry's weights were last brought up to date
  std::vector<std::uint64_t> touched_;  // step in which each packed entry was last add()ed
  std::vector<std::int32_t> slot_;      // memory-sized: position of index i, kAbsent, or a staged entry
  // Entries new in this step, not yet stored: the first staged_count_ of these arrays. They are
  // sized once (room, not contents), so staging writes in place: add_gradient_rows appends
  // through a local cursor, without push_back's size and capacity updates in memory.
  std::vector<Index> staged_index_;     // their indices
  std::vector<Real> staged_value_;      // their stored values
  std::size_t staged_count_ = 0;
  double accumulated_ = 0;              // S = Σ a·scale over accumulate() calls since the last reset
  bool nothing_pending_ = false;        // every mark equals S (set by flush_all): flushes are no-ops
  // Every mark equals uniform_mark_ (set by flush_all, kept while the only marks written are
  // uniform_mark_ itself): the next flush_all needs no mark loads. Derived, not saved.
  // nothing_pending_ implies uniform marks at S; it stays a flag of its own because the
  // per-row and per-entry flushes test it, where one bool is cheaper than the two tests.
  bool uniform_marks_ = true;
  double uniform_mark_ = 0;

  // ---- decay and renormalisation (lazy_trace_decay.h, lazy_trace_decay.cpp) ----
  static constexpr std::uint64_t kResetEvery = 4096; // steps between resets of S (bounds its growth)
  // Renormalise when scale leaves [kLowestScale, 1 / kLowestScale] (lazy_trace_decay.h).
  static constexpr Real kLowestScale = sizeof(Real) == 4 ? Real(0x1p-24) : Real(0x1p-12);
  static bool needs_renormalising(Real scale) noexcept { return scale < kLowestScale || scale > 1 / kLowestScale; }
  void restart_scale_and_sum() noexcept;           // scale = 1, S = 0 (no entries stored)
  void renormalise_storage() noexcept;             // stored *= scale, scale = 1, marks = S = 0
  // Renormalises without flushing: stored *= 2^p, scale *= 2^-p for p = the exponent of scale
  // (scale = m·2^p, 1 <= m < 2), marks -= S then *= 2^-p, S = 0, the histogram shifted by p octaves. Every
  // product is exact, so each entry's pending update stored·(S − mark) keeps its value to the
  // bit and no weight is touched. Returns 2^p, or 0 (nothing changed) when some value would
  // leave the normal range of the bins (zero, subnormal, NaN or infinite entries, or a shift
  // too large): then the caller flushes and renormalises by scale itself.
  Real shift_storage() noexcept;
  // shift_storage()'s conditions at this scale: true with the bins in use [low, high] and the
  // exponent p of the shift, false when the shift cannot be made.
  bool shift_bins(Real scale, int& low, int& high, int& p) const noexcept;
  template <class L>
  void reset_accumulator(L& listener);             // flush all, then S = marks = 0

  Real scale_ = 1;
  Real inverse_scale_ = 1;              // 1 / scale_
  Real dead_below_ = 0;                 // threshold / scale_: untouched entries with |stored| below it are dead
  std::uint64_t step_ = 1;              // incremented by decay(); touched_ compares against it
  std::uint64_t steps_since_reset_ = 0;

  // ---- eviction and the cut (lazy_trace_cut.h, lazy_trace_cut.cpp) ----
  static constexpr int kSubBins = 2048;              // histogram of one digit inside the cut bin
  struct Candidate {      // an entry of the cut bin
    Real magnitude;       // |stored|
    Index index;          // weight index (ties: the higher index goes first)
    std::int32_t where;   // position in the packed arrays, or -1 - k for staged entry k
  };
  static constexpr Index kMostRowActions = 32;  // add_gradient_rows' shortcut: a row's slots fit a 32-bit mask
  static constexpr std::size_t kRowsAhead = 4;   // add_gradient_rows' pass 1 prefetches the slots of row k + this
  // Bits b < actions of a row of slots: stored (slot >= 0) and absent (kAbsent).
  static void row_masks(const std::int32_t* slots, Index actions, std::uint32_t& stored, std::uint32_t& absent) noexcept;
  // add_gradient_rows' second pass for rows that repeat: the stored entries have their adds;
  // every fresh entry (absent or kCounted) is staged or, when staged already, accumulates.
  void stage_gradient_rows_in_full(const SparseVector& rows, Index actions, Real c, const Real* g);
  // The largest fresh magnitude in the cut bin whose entries are sure losers, or -1.
  Real sure_loser_magnitude(int cut, std::size_t above) const;
  template <class L>
  void replace_with_staged(std::size_t position, std::size_t k, L& listener);  // the entry at position leaves, staged k (counted) takes its place
  void select_dead();                              // doomed_ = untouched entries below the threshold
  void select_evictions();                         // doomed_ and staged_bin_ = -1: the cap's victims
  void scan_stored(int cut);                       // doomed_ += stored entries below bin cut; candidates_ += those in it
  std::size_t refine_candidates(std::size_t from_cut);  // shrinks a large cut bin digit by digit; returns the sure losers
  // Like refine_candidates when the cut bin holds at most MagnitudeCounts::kMost distinct
  // magnitudes (an actor's fresh entries share a dozen values ρ·π(b)): returns the sure
  // losers, or kTooManyMagnitudes (candidates_ unchanged).
  std::size_t split_by_magnitude(std::size_t from_cut);
  static constexpr std::size_t kTooManyMagnitudes = ~std::size_t{0};  // its answer beyond that
  template <class L>
  void remove_doomed(L& listener);                 // flush, report and remove doomed_ (ascending positions)

  TraceHistogram histogram_;            // bins of bin_of(stored) over the stored (and counted staged) entries
  std::vector<std::int32_t> staged_bin_;  // the staged entries' bins in select_evictions (-1: dropped)
  std::vector<std::uint32_t> sub_bins_; // second-level histogram (reused)
  std::vector<Candidate> candidates_;   // reused; no allocation per step
  std::vector<std::uint32_t> doomed_;   // positions to remove, ascending (reused)
  std::vector<std::uint32_t> merged_;   // scratch for merging doomed_ lists
  std::vector<std::uint32_t> scan_positions_;  // scan_stored's scratch: positions found by its packed compares
  MagnitudeCounts fresh_magnitudes_;    // add_gradient_rows' fresh entries
  MagnitudeCounts cut_magnitudes_;      // split_by_magnitude's candidates (reused)
  std::vector<std::int32_t> action_slots_;  // per action: the slot of |x·g_b| for the current x
  std::vector<Real> action_values_;         // per action: x·g_b in stored units, for the current x
  std::vector<std::uint32_t> row_fresh_;    // per row of add_gradient_rows: its fresh mask from pass 1, for pass 2
  std::uint64_t evictions_ = 0;
};

}  // namespace horde

#include "core/learners/lazy_trace_storage.h"
#include "core/learners/lazy_trace_decay.h"
#include "core/learners/lazy_trace_cut.h"
