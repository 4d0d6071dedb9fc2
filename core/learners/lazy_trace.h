// The eligibility trace every learner uses: the same values as core/sparse_trace.h
// (decay, threshold drop, cap keeping the largest magnitudes, ties to the lower index) but
// organised so that a learner's step costs O(active features), not O(trace entries):
//  - decay is O(1): entries are stored as e_i = scale · stored_i and decay multiplies `scale`
//    (stored values are renormalised when scale leaves [2^-R, 2^R], which also bounds the
//    cancellation in S − mark below to ~2^R ulps of S (a double): R = 24 in the float build, an
//    error of ~2^-29 relative, below float's 2^-24, and a renormalisation only every ~37 steps at
//    γλ = 0.64; R = 12 in the double build, ~1e-12 relative). A renormalisation multiplies the
//    stored values by a power of two 2^p and S − mark by 2^-p (S restarts at 0), which keeps
//    every value and every pending update to the bit, so it flushes nothing; only entries
//    outside the normal range of the bins (exactly 0, subnormal, NaN) make it flush everything
//    and rescale by the whole scale instead;
//  - the weight update θ += a·e is O(1) too: accumulate(a) adds a·scale to a running sum S,
//    and each entry remembers S when its weights were last brought up to date (its mark), so
//    θ_i lags the truth by α·stored_i·(S − mark_i) (its "pending" update). A listener (the
//    learner) is told to apply an entry's pending update just before its stored value changes,
//    before it leaves, and before a renormalisation that cannot keep it exactly (see above), so
//    nothing is ever lost; reads of θ_i either flush first or add the pending part on the fly;
//  - entries new in a step are staged, not inserted, until settle() knows the cut: one that
//    would be evicted at once costs only its staging (and add_gradient_rows, an actor's adds,
//    does not even stage most of Off-PAC's 12·289 gradient entries); a histogram of log-magnitudes, updated where entries change, locates the
//    cut bin; only that bin is ordered (when large: split by counting its distinct magnitudes
//    if they are few, as an actor's are, else refined by a second histogram; then
//    nth_element on what is left), those below it go without sorting, and the stored
//    entries are scanned only when some of them may go;
//  - after flush_all() nothing is pending until the next accumulate(): flushes return at once;
//    and until an entry is flushed on its own, the marks are all equal, so that the next
//    flush_all() (an actor's, every step) reads no marks.
// Semantics per step (decay(f); add(...)...; settle()), as SparseTrace::scale_and_add + cap:
// e = f·e, entries with |e_i| < threshold are dropped (an entry added in this step is kept
// until the next step, as SparseTrace keeps a fresh entry until its next decay), then the
// adds accumulate or replace, then if more than `cap` entries remain the smallest |e_i| go,
// ties broken by keeping the lower index.
#pragma once

#include <algorithm>
#include <bit>
#include <climits>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "core/learners/trace_params.h"
#include "core/prefetch.h"
#include "core/real.h"
#include "core/sparse_vector.h"

namespace horde {

class StateReader;  // core/horde/state_archive.h
class StateWriter;

// What a LazyTrace tells its learner. A learner passes its own struct with these members;
// this one ignores everything (a trace used on its own, e.g. as a monitor's input). A
// listener only points at the learner's state, so the trace may copy it (add_each does,
// to keep it in registers).
struct NoTraceListener {
  void flush(Index, double) noexcept {}  // apply the pending update: θ_i += α·pending for each vector
  void dropped(Index, Real) noexcept {}  // entry i with this stored value left the trace
  void rescaled(Real) noexcept {}        // every stored value was multiplied by this factor
  void cleared() noexcept {}             // the trace became empty (after flushing every entry)
};

// A listener whose dropped() does nothing may say so with `static constexpr bool kIgnoresDrops
// = true`; the trace then need not call it (add_gradient_rows skips a loop over its losers).
template <class L>
constexpr bool kIgnoresDrops = requires { requires L::kIgnoresDrops; };

// A listener may also offer `void prefetch_flush(Index i)`: settle() then calls it for every
// entry the cap evicts before it flushes any, so that the cache misses of their weights overlap.
template <class L>
constexpr bool kPrefetchesFlushes = requires(L& l) { l.prefetch_flush(Index{}); };

// The stored value of one entry before and after an add().
struct StoredChange {
  Real before;  // 0 for a new entry (and for a dead one that restarts)
  Real after;
};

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
  // sure to evict is never staged: a first pass applies the adds to stored entries and counts
  // the fresh ones into the histogram, which locates the cut bin over all entries; the second
  // pass stages only the fresh entries that can survive: those below the cut bin, and those in
  // it with more than cap entries known to be larger (bins above, larger fresh magnitudes), are
  // sure losers. (In Off-PAC most of the 12·|ψ| fresh entries are.) Their
  // listener.dropped() comes in the second pass, not in settle(). Without that shortcut (a
  // replacing trace, entries staged earlier in the step, stored entries that the threshold may
  // drop, a row twice) it stages everything, as add_row does.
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
  void settle(L& listener) {                          // ends the adds: threshold and cap
    begin_settle(listener);
    finish_settle(listener);
  }
  void settle() { NoTraceListener l; settle(l); }
  // settle() in two halves, for a caller with work to overlap with the cache misses of the
  // evicted entries (begin_settle chooses them and starts loading their lines): in between,
  // only reads (stored_at, pending, dot), no adds.
  template <class L>
  void begin_settle(L& listener);
  template <class L>
  void finish_settle(L& listener);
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

 private:
  static constexpr std::int32_t kAbsent = -1;        // slot_: not stored; <= -2: staged entry -2 - slot
  static constexpr std::int32_t kCounted = INT32_MIN; // slot_, inside add_gradient_rows: a row's first fresh slot, counted, not staged
  static constexpr int kBinBits = 12;                // histogram of 4096 logarithmic bins
  static constexpr int kBins = 1 << kBinBits;
  static constexpr int kGroupBits = 6;               // bins are summed in groups of 64 for fast scans
  static constexpr int kGroups = kBins >> kGroupBits;
  static constexpr int kSubBins = 2048;              // histogram of one digit inside the cut bin
  static constexpr std::uint64_t kResetEvery = 4096; // steps between resets of S (bounds its growth)
  // Renormalise when scale leaves [kLowestScale, 1 / kLowestScale] (see the top of this file).
  static constexpr Real kLowestScale = sizeof(Real) == 4 ? Real(0x1p-24) : Real(0x1p-12);
  static bool needs_renormalising(Real scale) noexcept { return scale < kLowestScale || scale > 1 / kLowestScale; }

  struct Candidate {      // an entry of the cut bin
    Real magnitude;       // |stored|
    Index index;          // weight index (ties: the higher index goes first)
    std::int32_t where;   // position in the packed arrays, or -1 - k for staged entry k
  };

  static int bin_of(Real stored) noexcept;     // 8 exponent and 4 mantissa bits of |stored|: monotone
  static int digit_of(Real stored, int level) noexcept;  // level-th group of bits below the bin's: monotone inside it
  static constexpr int kLevels = sizeof(Real) == 4 ? 2 : 5;  // digit levels below the bin
  void count(int bin, int delta) noexcept { count_in(bins_.data(), groups_.data(), bin, delta); }  // histogram update
  static void count_in(std::uint32_t* bins, std::uint32_t* groups, int bin, int delta) noexcept;  // count() on these arrays
  // The packed arrays, the histogram, S and the step as one value: the step of add() for a
  // stored entry, written once. add() makes one per call; add_each keeps one in registers for
  // its whole loop (through the members, every store would make the compiler reload them).
  struct StoredArrays {
    Real* stored;
    double* mark;
    std::uint64_t* touched;
    std::uint32_t* bins;
    std::uint32_t* groups;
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
    return {stored_.data(), mark_.data(), touched_.data(), bins_.data(), groups_.data(), accumulated_, step_,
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
  static constexpr Index kMostRowActions = 32;  // add_gradient_rows' shortcut: a row's slots fit a 32-bit mask
  static constexpr std::size_t kRowsAhead = 4;   // add_gradient_rows' pass 1 prefetches the slots of row k + this
  // Bits b < actions of a row of slots: stored (slot >= 0) and absent (kAbsent).
  static void row_masks(const std::int32_t* slots, Index actions, std::uint32_t& stored, std::uint32_t& absent) noexcept;
  // add_gradient_rows' second pass for rows that repeat: the stored entries have their adds;
  // every fresh entry (absent or kCounted) is staged or, when staged already, accumulates.
  void stage_gradient_rows_in_full(const SparseVector& rows, Index actions, Real c, const Real* g);
  int lowest_bin_reaching(std::size_t rank) const noexcept;  // smallest b with #entries in bins <= b >= rank
  std::size_t count_up_to(int bin) const noexcept;           // #entries in bins <= bin
  void remove_at(std::size_t position) noexcept;  // swap-remove, keeping slot_ and the histogram right
  void insert_staged(std::size_t k);               // staged entry k joins the packed arrays
  template <class L>
  void replace_with_staged(std::size_t position, std::size_t k, L& listener);  // the entry at position leaves, staged k (counted) takes its place
  void clear_storage() noexcept;                   // empties everything (pending updates already flushed)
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
  void shift_histogram(int low, int high, int by) noexcept;  // bins [low, high] (all in use) move by `by`; groups recounted
  void select_dead();                              // doomed_ = untouched entries below the threshold
  void select_evictions();                         // doomed_ and staged_bin_ = -1: the cap's victims
  void scan_stored(int cut);                       // doomed_ += stored entries below bin cut; candidates_ += those in it
  static Real lower_edge(int bin) noexcept;        // smallest |x| with bin_of(x) >= bin
  std::size_t refine_candidates(std::size_t from_cut);  // shrinks a large cut bin digit by digit; returns the sure losers
  // Like refine_candidates when the cut bin holds at most MagnitudeCounts::kMost distinct
  // magnitudes (an actor's fresh entries share a dozen values ρ·π(b)): returns the sure
  // losers, or kTooManyMagnitudes (candidates_ unchanged).
  std::size_t split_by_magnitude(std::size_t from_cut);
  static constexpr std::size_t kTooManyMagnitudes = ~std::size_t{0};  // its answer beyond that
  template <class L>
  void remove_doomed(L& listener);                 // flush, report and remove doomed_ (ascending positions)
  template <class L>
  void reset_accumulator(L& listener);             // flush all, then S = marks = 0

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
  std::vector<std::int32_t> staged_bin_;  // their bins in select_evictions (-1: dropped)
  std::vector<std::uint32_t> bins_;     // histogram of bin_of(stored) over the stored (and counted staged) entries
  std::vector<std::uint32_t> groups_;   // sums of bins_ over groups of 64
  std::vector<std::uint32_t> sub_bins_; // second-level histogram (reused)
  std::vector<Candidate> candidates_;   // reused; no allocation per step
  std::vector<std::uint32_t> doomed_;   // positions to remove, ascending (reused)
  std::vector<std::uint32_t> merged_;   // scratch for merging doomed_ lists
  std::vector<std::uint32_t> scan_positions_;  // scan_stored's scratch: positions found by its packed compares
  // Entries counted per distinct magnitude, in a small open-addressing table hashed on the
  // bits: the cut bin's candidates (split_by_magnitude) and add_gradient_rows' fresh entries
  // (an actor's rows share a few dozen values x·g_b) have few distinct magnitudes.
  struct MagnitudeCounts {
    static constexpr std::size_t kMost = 32, kSlots = 64;  // distinct magnitudes counted; table size
    struct Count {
      Real magnitude;
      std::uint32_t count;
    };
    Real magnitude[kSlots];
    std::uint32_t count[kSlots];  // entries of each magnitude
    bool used[kSlots];            // slot holds a magnitude (possibly with count 0)
    std::size_t distinct = 0;
    bool overflow = false;  // more than kMost distinct (or a NaN): not used
    void reset() noexcept;
    std::int32_t slot(Real m) noexcept;  // m's slot (added when new), or -1 on overflow
    std::size_t ascending(Count* out) const;  // the magnitudes with count > 0, ascending, into out[0, kMost)
    void count_into(LazyTrace& trace, int sign) const noexcept;  // ± every count into trace's histogram
  };
  MagnitudeCounts fresh_magnitudes_;    // add_gradient_rows' fresh entries
  MagnitudeCounts cut_magnitudes_;      // split_by_magnitude's candidates (reused)
  std::vector<std::int32_t> action_slots_;  // per action: the slot of |x·g_b| for the current x
  std::vector<Real> action_values_;         // per action: x·g_b in stored units, for the current x
  std::vector<std::uint32_t> row_fresh_;    // per row of add_gradient_rows: its fresh mask from pass 1, for pass 2
  // The largest fresh magnitude in the cut bin whose entries are sure losers, or -1.
  Real sure_loser_magnitude(int cut, std::size_t above) const;
  Real scale_ = 1;
  Real inverse_scale_ = 1;              // 1 / scale_
  Real dead_below_ = 0;                 // threshold / scale_: untouched entries with |stored| below it are dead
  double accumulated_ = 0;              // S = Σ a·scale over accumulate() calls since the last reset
  std::uint64_t step_ = 1;              // incremented by decay(); touched_ compares against it
  std::uint64_t steps_since_reset_ = 0;
  std::uint64_t evictions_ = 0;
  bool nothing_pending_ = false;        // every mark equals S (set by flush_all): flushes are no-ops
  // Every mark equals uniform_mark_ (set by flush_all, kept while the only marks written are
  // uniform_mark_ itself): the next flush_all needs no mark loads. Derived, not saved.
  // nothing_pending_ implies uniform marks at S; it stays a flag of its own because the
  // per-row and per-entry flushes test it, where one bool is cheaper than the two tests.
  bool uniform_marks_ = true;
  double uniform_mark_ = 0;
  bool settling_over_cap_ = false;      // between begin_settle and finish_settle: the cap evicts doomed_
  void set_uniform_marks(double mark) noexcept {
    uniform_marks_ = true;
    uniform_mark_ = mark;
  }
  void note_mark(double mark) noexcept {  // one entry's mark was set to mark
    if (mark != uniform_mark_) uniform_marks_ = false;
  }

 public:
  // Checkpoints (learner_state.cpp): load() into an object built with the same parameters.
  void save(StateWriter& out) const;
  void load(StateReader& in);

 private:
  template <class Self, class Archive>
  static void fields(Self& self, Archive& archive);  // the members save() and load() move
};

// ---- inline and template members ----

inline int LazyTrace::bin_of(Real stored) noexcept {
#ifdef HORDE_REAL_DOUBLE
  // The float bins below for a double: its exponent re-biased to 8 bits, clamped at both ends.
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(stored) & 0x7fffffffffffffffull;
  const int e = static_cast<int>(bits >> 52) - 1023 + 127;
  const int b = (e << 4) | static_cast<int>((bits >> 48) & 15);
  return e <= 0 ? 0 : (e >= 255 ? kBins - 1 : b);
#else
  // The bits of a non-negative float order like the float: the top 12 bits after the sign
  // (exponent and 4 mantissa bits) are a logarithmic bin.
  return static_cast<int>((std::bit_cast<std::uint32_t>(stored) & 0x7fffffffu) >> 19);
#endif
}

inline int LazyTrace::digit_of(Real stored, int level) noexcept {
  // Below the bin's top bits, the rest of |stored|'s bits in groups of at most 11, from the
  // most significant: inside one bin they order entries exactly like |stored| does.
#ifdef HORDE_REAL_DOUBLE
  static constexpr int kShift[kLevels] = {37, 26, 15, 4, 0};
  static constexpr std::uint64_t kMask[kLevels] = {2047, 2047, 2047, 2047, 15};
  return static_cast<int>((std::bit_cast<std::uint64_t>(stored) >> kShift[level]) & kMask[level]);
#else
  static constexpr int kShift[kLevels] = {8, 0};
  static constexpr std::uint32_t kMask[kLevels] = {2047, 255};
  return static_cast<int>((std::bit_cast<std::uint32_t>(stored) >> kShift[level]) & kMask[level]);
#endif
}

inline void LazyTrace::count_in(std::uint32_t* bins, std::uint32_t* groups, int bin, int delta) noexcept {
  bins[static_cast<std::size_t>(bin)] += static_cast<std::uint32_t>(delta);
  groups[static_cast<std::size_t>(bin >> kGroupBits)] += static_cast<std::uint32_t>(delta);
}

[[gnu::always_inline]] inline void LazyTrace::StoredArrays::set(std::size_t k, Real old, Real updated) const noexcept {
  stored[k] = updated;
  touched[k] = step;
  const int before = bin_of(old), after = bin_of(updated);
  if (before != after) {
    count_in(bins, groups, before, -1);
    count_in(bins, groups, after, +1);
  }
}

template <class L>
[[gnu::always_inline]] inline bool LazyTrace::StoredArrays::catch_up(std::size_t k, Index i, L& listener) const {
  if (mark[k] == sum) return false;
  listener.flush(i, static_cast<double>(stored[k]) * (sum - mark[k]));
  mark[k] = sum;
  return true;
}

template <class L>
[[gnu::always_inline]] inline StoredChange LazyTrace::StoredArrays::add(std::size_t k, Index i, Real delta, L& listener,
                                                                        bool& caught_up) const {
  if (catch_up(k, i, listener)) caught_up = true;  // the weights catch up before stored_k changes
  const Real old = stored[k];
  // An untouched entry below the threshold is already dead (SparseTrace drops it on decay):
  // it restarts from the new value instead of accumulating onto the remainder.
  const bool dead = touched[k] != step && std::abs(old) < dead_below;
  const Real updated = (dead || replacing) ? delta : old + delta;
  set(k, old, updated);
  return {old, updated};
}

inline Real LazyTrace::stored_at(Index i) const noexcept {
  const std::int32_t pos = slot_[i];
  if (pos >= 0) return stored_[static_cast<std::size_t>(pos)];
  if (pos == kAbsent) return 0;
  return staged_value_[static_cast<std::size_t>(-2 - pos)];  // between add() and settle()
}

inline double LazyTrace::PendingReader::operator()(Index i) const noexcept {
  const std::int32_t pos = slot[i];
  if (pos < 0) return 0;  // absent, or staged in this step (nothing accumulated since)
  const std::size_t k = static_cast<std::size_t>(pos);
  return static_cast<double>(stored[k]) * (sum - mark[k]);
}

inline double LazyTrace::pending(Index i) const noexcept { return pending_reader()(i); }

template <class L>
inline void LazyTrace::catch_up(std::size_t k, Index i, L& listener) {
  if (stored_arrays().catch_up(k, i, listener)) uniform_marks_ = false;  // this mark now differs from the others
}

template <class L>
[[gnu::always_inline]] inline void LazyTrace::flush(Index i, L& listener) {
  if (nothing_pending_) return;
  const std::int32_t pos = slot_[i];
  if (pos < 0) return;
  const std::size_t k = static_cast<std::size_t>(pos);
  catch_up(k, i, listener);
}

template <class L>
void LazyTrace::flush_row(Index first, Index count, L& listener) {
  if (nothing_pending_) return;
  const std::int32_t* slots = slot_.data() + first;
  // Stored positions are >= 0, absent and staged entries negative: the AND of the row is
  // negative exactly when nothing in it is stored.
  std::int32_t all = -1;
  for (Index b = 0; b < count; ++b) all &= slots[b];
  if (all < 0) return;
  for (Index b = 0; b < count; ++b) {
    const std::int32_t pos = slots[b];
    if (pos < 0) continue;
    const std::size_t k = static_cast<std::size_t>(pos);
    catch_up(k, first + b, listener);
  }
}

template <Index kCount, class L>
void LazyTrace::flush_row(Index first, L& listener) {
  static_assert(kCount <= 32, "a row's stored entries are found through a 32-bit mask");
  if (nothing_pending_) return;
  const std::int32_t* slots = slot_.data() + first;
  // Bit b set when slot b is stored (>= 0). With SSE2 the sign bits of four slots at a time.
  std::uint32_t stored_mask = 0;
#if defined(__SSE2__)
  if constexpr (kCount % 4 == 0) {
    for (Index q = 0; q < kCount; q += 4) {
      __m128i four;
      std::memcpy(&four, slots + q, sizeof four);
      stored_mask |= static_cast<std::uint32_t>(~_mm_movemask_ps(_mm_castsi128_ps(four)) & 15) << q;
    }
  } else
#endif
  {
    for (Index b = 0; b < kCount; ++b) stored_mask |= static_cast<std::uint32_t>(slots[b] >= 0) << b;
  }
  for (; stored_mask != 0; stored_mask &= stored_mask - 1) {
    const Index b = static_cast<Index>(std::countr_zero(stored_mask));
    const std::size_t k = static_cast<std::size_t>(slots[b]);
    catch_up(k, first + b, listener);
  }
}

template <class L>
void LazyTrace::flush_all(L& listener) {
  if (nothing_pending_) return;
  // Local copies and the marks written afterwards in one fill: the listener's stores cannot
  // then alias anything the loop reads.
  const std::size_t n = index_.size();
  const double sum = accumulated_;
  const Index* idx = index_.data();
  const Real* s = stored_.data();
  const double* mark = mark_.data();
  if (uniform_marks_) {  // the actor's case (flush_all every step): no mark to load or compare
    const double since = sum - uniform_mark_;  // sum - mark[k] for every k; 0 exactly when they are equal
    if (since != 0)
      for (std::size_t k = 0; k < n; ++k) listener.flush(idx[k], static_cast<double>(s[k]) * since);
  } else {
    for (std::size_t k = 0; k < n; ++k)
      if (mark[k] != sum) listener.flush(idx[k], static_cast<double>(s[k]) * (sum - mark[k]));
  }
  std::fill(mark_.begin(), mark_.end(), sum);
  set_uniform_marks(sum);
  nothing_pending_ = true;
}

template <class L>
void LazyTrace::reset_accumulator(L& listener) {
  flush_all(listener);
  accumulated_ = 0;
  std::fill(mark_.begin(), mark_.end(), 0.0);
  set_uniform_marks(0);
  steps_since_reset_ = 0;
}

template <class L>
void LazyTrace::clear(L& listener) {
  flush_all(listener);
  clear_storage();
  listener.cleared();
}

template <class L>
void LazyTrace::decay(Real factor, L& listener) {
  ++step_;
  if (factor == 0) {
    clear(listener);
    return;
  }
  if (index_.empty()) {  // nothing to scale: restart the scale and the sum
    restart_scale_and_sum();
    return;
  }
  scale_ *= factor;
  if (needs_renormalising(scale_)) {
    if (const Real by = shift_storage(); by != 0) {  // the usual case: exact, no flush
      listener.rescaled(by);
    } else {
      const Real all = scale_;
      reset_accumulator(listener);
      renormalise_storage();
      listener.rescaled(all);
    }
  } else if (++steps_since_reset_ > kResetEvery) {
    reset_accumulator(listener);
  }
  inverse_scale_ = 1 / scale_;
  dead_below_ = params_.threshold * inverse_scale_;
}

template <class L>
[[gnu::always_inline]] inline StoredChange LazyTrace::add(Index i, Real value, L& listener) {
  const std::int32_t pos = slot_[i];
  const Real delta = value * inverse_scale_;
  if (pos >= 0) {
    bool caught_up = false;
    const StoredChange change = stored_arrays().add(static_cast<std::size_t>(pos), i, delta, listener, caught_up);
    if (caught_up) uniform_marks_ = false;  // this mark now differs from the others
    return change;
  }
  return add_unstored(i, pos, value, delta);
}

inline StoredChange LazyTrace::add_unstored(Index i, std::int32_t pos, Real value, Real delta) {
  return params_.kind == TraceKind::replacing ? add_unstored_as<true>(i, pos, value, delta)
                                              : add_unstored_as<false>(i, pos, value, delta);
}

template <bool kReplacing>
inline StoredChange LazyTrace::add_unstored_as(Index i, std::int32_t pos, Real value, Real delta) {
  if (pos == kAbsent) {
    if (value == 0 && !kReplacing) return {0, 0};  // nothing to store
    stage(i, slot_[i], delta);
    return {0, delta};
  }
  Real& staged = staged_value_[static_cast<std::size_t>(-2 - pos)];  // staged earlier in this step
  const Real old = staged;
  staged = kReplacing ? delta : staged + delta;
  return {old, staged};
}

inline void LazyTrace::add(const SparseVector& phi, Real c) {
  if (c == 0 && params_.kind == TraceKind::accumulating) return;  // e += 0
  NoTraceListener l;
  const Index* idx = phi.indices();
  const Real* val = phi.values();
  for (std::size_t k = 0; k < phi.size(); ++k) add(idx[k], c * val[k], l);
}

template <class Pass>
Pass LazyTrace::add_each(const SparseVector& phi, Index stride, Index offset, Real c, Pass pass) {
  const bool replacing = params_.kind == TraceKind::replacing;
  if (c == 0 && !replacing) {  // e += 0: flush and visit only
    const Index* idx = phi.indices();
    const Real* val = phi.values();
    for (std::size_t k = 0; k < phi.size(); ++k) {
      const Index i = idx[k] * stride + offset;
      flush(i, pass);
      const Real s = stored_at(i);
      pass(i, val[k], StoredChange{s, s});
    }
    return pass;
  }
  // The kind and a unit stride as constants: fewer tests and fewer live registers per entry.
  const bool unit = stride == 1 && offset == 0;
  if (replacing)
    return unit ? add_each_as<true, true>(phi, 1, 0, c, pass) : add_each_as<true, false>(phi, stride, offset, c, pass);
  return unit ? add_each_as<false, true>(phi, 1, 0, c, pass) : add_each_as<false, false>(phi, stride, offset, c, pass);
}

template <bool kReplacing, bool kUnitStride, class Pass>
Pass LazyTrace::add_each_as(const SparseVector& phi, Index stride, Index offset, Real c, Pass pass) {
  // add() for each entry, with the arrays, S and the step read once.
  const Index* idx = phi.indices();
  const Real* val = phi.values();
  const std::size_t n = phi.size();
  const std::int32_t* slot = slot_.data();
  StoredArrays arrays = stored_arrays();
  arrays.replacing = kReplacing;
  const Real inverse_scale = inverse_scale_;
  bool caught_up = false;
  for (std::size_t k = 0; k < n; ++k) {
    const Index i = kUnitStride ? idx[k] : idx[k] * stride + offset;
    const Real value = c * val[k];
    const Real delta = value * inverse_scale;
    const std::int32_t pos = slot[i];
    const StoredChange change = pos >= 0 ? arrays.add(static_cast<std::size_t>(pos), i, delta, pass, caught_up)
                                         : add_unstored_as<kReplacing>(i, pos, value, delta);  // absent or staged
    pass(i, val[k], change);
  }
  if (caught_up) uniform_marks_ = false;
  return pass;
}

template <class L>
void LazyTrace::add_row(Index first, Index count, const Real* values, L& listener) {
  std::int32_t* slots = slot_.data() + first;
  for (Index b = 0; b < count; ++b) add_to_row(first + b, slots[b], values[b], listener);
}

template <class L>
[[gnu::always_inline]] inline void LazyTrace::add_to_row(Index i, std::int32_t& slot, Real value, L& listener) {
  if (slot == kAbsent) {  // the common case for an actor: a new entry, staged
    if (value == 0 && params_.kind == TraceKind::accumulating) return;
    stage(i, slot, value * inverse_scale_);
  } else {
    add(i, value, listener);
  }
}

template <class L>
void LazyTrace::add_gradient_rows(const SparseVector& rows, Index actions, Real c, const Real* g, L& listener) {
  const Index* idx = rows.indices();
  const Real* val = rows.values();
  const std::size_t n = rows.size();
  const bool may_filter = params_.kind == TraceKind::accumulating && staged_count_ == 0 &&
                          actions <= kMostRowActions &&
                          (params_.threshold == 0 || count_up_to(bin_of(dead_below_)) == 0);
  if (!may_filter) {
    for (std::size_t k = 0; k < n; ++k) {
      const Real x = c * val[k];
      const Index first = idx[k] * actions;
      for (Index b = 0; b < actions; ++b) add_to_row(first + b, slot_[first + b], x * g[b], listener);
    }
    return;
  }
  if (action_slots_.size() < actions) {
    action_slots_.resize(actions);
    action_values_.resize(actions);
  }
  if (row_fresh_.size() < n) row_fresh_.resize(n);  // rare: more rows than ever before
  std::uint32_t* row_fresh = row_fresh_.data();
  if (staged_index_.size() < n * actions) grow_staging(n * actions);  // pass 2 appends without checks
  // After flush_all() (an actor's step) the stored adds need no flush; and no entry can be dead
  // (may_filter), so add_to_live() gives what add() would.
  const bool nothing_pending = nothing_pending_;
  const StoredArrays arrays = stored_arrays();  // pass 1 inserts nothing: the arrays stay where they are

  // Pass 1: stored entries take their adds; fresh ones are only counted, by distinct magnitude
  // (rows with the same x share the magnitudes |x·g_b|: looked up once per x). Each row's
  // lowest fresh slot is marked kCounted, so that a row seen twice is noticed.
  std::size_t fresh = 0;
  bool repeated = false;
  MagnitudeCounts& magnitudes = fresh_magnitudes_;
  magnitudes.reset();
  std::int32_t* action_slot = action_slots_.data();
  const std::uint32_t row_bits = actions == 32 ? ~0u : (1u << actions) - 1;
  bool looked_up = false;
  Real slots_x = 0;          // the x that action_slot, nonzero and per_action hold
  std::uint32_t nonzero = 0; // bit b: x·g_b != 0 (accumulating: an absent entry plus 0 stays absent)
  // Fresh entries per action for slots_x, folded into the magnitude counts when x changes.
  alignas(16) std::uint32_t per_action[kMostRowActions] = {};
  auto fold_per_action = [&] {
    for (Index b = 0; b < actions; ++b) {
      if (per_action[b] == 0) continue;
      fresh += per_action[b];
      if (!magnitudes.overflow) magnitudes.count[action_slot[b]] += per_action[b];
      per_action[b] = 0;
    }
  };
#if defined(__SSE2__)
  const bool in_quads = actions % 4 == 0;  // rows read as SSE2 vectors of four slots
  __m128i nonzero_lanes[kMostRowActions / 4];  // nonzero as all-ones lanes
#endif
  for (std::size_t k = 0; k < n; ++k) {
    const Real x = c * val[k];
    const Index first = idx[k] * actions;
    std::int32_t* slots = slot_.data() + first;
    // Into L1 a few rows ahead: OffPAC::update prefetches every row a critic step earlier,
    // and by now the critic's traffic has often pushed them out of L1.
    if (k + kRowsAhead < n) prefetch_row(idx[k + kRowsAhead] * actions, actions);
    if (!looked_up || !(x == slots_x)) {
      fold_per_action();
      nonzero = 0;
      for (Index b = 0; b < actions; ++b) {
        const Real v = x * g[b];
        if (v == 0) continue;
        nonzero |= 1u << b;
        action_slot[b] = magnitudes.slot(std::abs(v * inverse_scale_));
      }
#if defined(__SSE2__)
      for (Index q = 0; in_quads && q < actions; q += 4) {
        const auto lane = [&](Index b) { return -static_cast<int>((nonzero >> (q + b)) & 1); };
        nonzero_lanes[q / 4] = _mm_set_epi32(lane(3), lane(2), lane(1), lane(0));
      }
#endif
      looked_up = true;
      slots_x = x;
    }
    std::uint32_t stored_bits = 0, absent_bits = 0;
#if defined(__SSE2__)
    if (in_quads) {  // masks and per-action counts four slots at a time
      const __m128i absent = _mm_set1_epi32(kAbsent);
      for (Index q = 0; q < actions; q += 4) {
        __m128i four;
        std::memcpy(&four, slots + q, sizeof four);
        stored_bits |= static_cast<std::uint32_t>(~_mm_movemask_ps(_mm_castsi128_ps(four)) & 15) << q;
        const __m128i is_absent = _mm_cmpeq_epi32(four, absent);
        absent_bits |= static_cast<std::uint32_t>(_mm_movemask_ps(_mm_castsi128_ps(is_absent))) << q;
        __m128i counts = _mm_load_si128(reinterpret_cast<const __m128i*>(per_action + q));
        counts = _mm_sub_epi32(counts, _mm_and_si128(is_absent, nonzero_lanes[q / 4]));  // lanes are -1
        _mm_store_si128(reinterpret_cast<__m128i*>(per_action + q), counts);
      }
    } else
#endif
    {
      row_masks(slots, actions, stored_bits, absent_bits);
      for (std::uint32_t m = absent_bits & nonzero; m != 0; m &= m - 1) ++per_action[std::countr_zero(m)];
    }
    if (row_bits & ~(stored_bits | absent_bits)) repeated = true;  // a kCounted mark: the row came before
    for (std::uint32_t m = stored_bits; m != 0; m &= m - 1) {
      const Index b = static_cast<Index>(std::countr_zero(m));
      if (nothing_pending) {
        add_to_live(arrays, static_cast<std::size_t>(slots[b]), x * g[b]);
      } else {
        add_out_of_line(first + b, x * g[b], listener);
      }
    }
    const std::uint32_t fresh_bits = absent_bits & nonzero;
    row_fresh[k] = fresh_bits;  // pass 2 finds the same slots fresh (kCounted counts as fresh)
    if (fresh_bits != 0) slots[std::countr_zero(fresh_bits)] = kCounted;
  }
  fold_per_action();
  if (repeated) {  // values are sums and the counts are wrong: stage everything, as add_row does
    stage_gradient_rows_in_full(rows, actions, c, g);
    return;
  }
  // The cut over all entries: the fresh ones join the histogram for the count, then leave it
  // again (settle() bins what is staged). Without the counts, everything is staged.
  const std::size_t total = index_.size() + fresh;
  int keep_from = -1;        // fresh entries in lower bins are sure losers
  Real drop_up_to = -1;      // and so are those of bin keep_from up to this magnitude
  if (!magnitudes.overflow && total > params_.cap) {
    magnitudes.count_into(*this, +1);
    keep_from = lowest_bin_reaching(total - params_.cap);
    drop_up_to = sure_loser_magnitude(keep_from, total - count_up_to(keep_from));
    magnitudes.count_into(*this, -1);
  }
  // Pass 2, in the same order as add_row: fresh entries staged, or dropped as sure losers
  // (decided once per x and action).
  std::size_t dropped = 0;
  Real* action_value = action_values_.data();
  bool decided = false;
  Real decided_x = 0;
  std::uint32_t drops = 0;  // bit b: fresh entries of action b are sure losers, for decided_x
  // Room for every fresh entry was made above; the cursor stays in a register.
  Index* staged_index = staged_index_.data();
  Real* staged_value = staged_value_.data();
  std::size_t staged = 0;  // nothing was staged before (may_filter)
  for (std::size_t k = 0; k < n; ++k) {
    // The row's fresh slots as pass 1 found them: no row repeats (else the fallback above), so
    // only pass 1's own kCounted mark has changed in them since.
    const std::uint32_t fresh_bits = row_fresh[k];
    if (fresh_bits == 0) continue;
    const Real x = c * val[k];
    const Index first = idx[k] * actions;
    std::int32_t* slots = slot_.data() + first;
    if (!decided || !(x == decided_x)) {
      drops = 0;
      for (Index b = 0; b < actions; ++b) {
        const Real v = x * g[b];
        const Real value = v * inverse_scale_;
        action_value[b] = value;
        const int bin = bin_of(value);
        drops |= static_cast<std::uint32_t>(bin < keep_from || (bin == keep_from && std::abs(value) <= drop_up_to)) << b;
      }
      decided = true;
      decided_x = x;
    }
    slots[std::countr_zero(fresh_bits)] = kAbsent;  // the row's mark from pass 1
    for (std::uint32_t m = fresh_bits & ~drops; m != 0; m &= m - 1) {
      const Index b = static_cast<Index>(std::countr_zero(m));
      stage_at(first + b, slots[b], action_value[b], staged_index, staged_value, staged);
    }
    if constexpr (!kIgnoresDrops<L>) {
      for (std::uint32_t m = fresh_bits & drops; m != 0; m &= m - 1) {
        const Index b = static_cast<Index>(std::countr_zero(m));
        listener.dropped(first + b, action_value[b]);  // never stored: nothing pending
        ++dropped;
      }
    }
  }
  staged_count_ = staged;
  // Pass 2 splits the fresh entries that pass 1 counted into staged (nothing was staged
  // before: may_filter) and dropped.
  if constexpr (kIgnoresDrops<L>) dropped = fresh - staged;
  evictions_ += dropped;
}

inline void LazyTrace::add_to_live(const StoredArrays& arrays, std::size_t k, Real value) const noexcept {
  const Real old = arrays.stored[k];
  arrays.set(k, old, old + value * inverse_scale_);  // as add() computes it
}

inline void LazyTrace::row_masks(const std::int32_t* slots, Index actions, std::uint32_t& stored,
                                 std::uint32_t& absent) noexcept {
  stored = absent = 0;
  Index b = 0;
#if defined(__SSE2__)
  const __m128i absent_slot = _mm_set1_epi32(kAbsent);
  for (; b + 4 <= actions; b += 4) {
    __m128i four;
    std::memcpy(&four, slots + b, sizeof four);
    stored |= static_cast<std::uint32_t>(~_mm_movemask_ps(_mm_castsi128_ps(four)) & 15) << b;  // sign bit clear
    const __m128i is_absent = _mm_cmpeq_epi32(four, absent_slot);
    absent |= static_cast<std::uint32_t>(_mm_movemask_ps(_mm_castsi128_ps(is_absent))) << b;
  }
#endif
  for (; b < actions; ++b) {
    const std::int32_t s = slots[b];
    stored |= static_cast<std::uint32_t>(s >= 0) << b;
    absent |= static_cast<std::uint32_t>(s == kAbsent) << b;
  }
}

template <class L>
void LazyTrace::remove_doomed(L& listener) {
  // From the highest position down, so that the entry swapped into a freed position is
  // never itself doomed.
  for (std::size_t d = doomed_.size(); d-- > 0;) {
    const std::size_t k = doomed_[d];
    const Index i = index_[k];
    if (mark_[k] != accumulated_) listener.flush(i, static_cast<double>(stored_[k]) * (accumulated_ - mark_[k]));
    listener.dropped(i, stored_[k]);
    remove_at(k);
  }
  doomed_.clear();
}

template <class L>
[[gnu::always_inline]] inline void LazyTrace::replace_with_staged(std::size_t position, std::size_t k, L& listener) {
  const Index gone = index_[position];
  const Real gone_value = stored_[position];
  if (mark_[position] != accumulated_)
    listener.flush(gone, static_cast<double>(gone_value) * (accumulated_ - mark_[position]));
  listener.dropped(gone, gone_value);
  count(bin_of(gone_value), -1);
  slot_[gone] = kAbsent;
  const Index i = staged_index_[k];
  slot_[i] = static_cast<std::int32_t>(position);
  index_[position] = i;
  stored_[position] = staged_value_[k];
  mark_[position] = accumulated_;  // settle() notes the mark once for all its insertions
  touched_[position] = step_;
}

template <class L>
void LazyTrace::begin_settle(L& listener) {
  select_dead();
  remove_doomed(listener);
  if (staged_count_ != 0) note_mark(accumulated_);  // every insertion below takes this mark
  settling_over_cap_ = index_.size() + staged_count_ > params_.cap;
  if (!settling_over_cap_) return;
  select_evictions();
  // The evicted entries left φ long ago: their slots (and weights) are cache misses, started together.
  for (const std::uint32_t k : doomed_) {
    prefetch(index_[k]);
    if constexpr (kPrefetchesFlushes<L>) listener.prefetch_flush(index_[k]);
  }
}

template <class L>
void LazyTrace::finish_settle(L& listener) {
  if (settling_over_cap_) {
    settling_over_cap_ = false;
    // Survivors take the places of the evicted entries (ascending), which saves a swap-remove
    // and an append per pair. Every place is taken: before settle() at most cap entries are
    // stored, so the survivors (cap − stored + evicted) are at least as many as the evicted.
    // The sizes are read once: neither the staged entries nor doomed_ change in this loop.
    const std::size_t staged = staged_count_, evicted = doomed_.size();
    std::size_t reused = 0;
    for (std::size_t k = 0; k < staged; ++k) {
      if (staged_bin_[k] < 0) {
        if constexpr (!kIgnoresDrops<L>) listener.dropped(staged_index_[k], staged_value_[k]);  // never stored
      } else if (reused < evicted) {
        replace_with_staged(doomed_[reused++], k, listener);
      } else {
        insert_staged(k);
      }
    }
    if (reused < evicted) {  // not reached (see above); kept so that the trace stays right regardless
      doomed_.erase(doomed_.begin(), doomed_.begin() + static_cast<std::ptrdiff_t>(reused));
      remove_doomed(listener);
    }
    doomed_.clear();
  } else {
    for (std::size_t k = 0; k < staged_count_; ++k) {
      count(bin_of(staged_value_[k]), +1);
      insert_staged(k);
    }
  }
  staged_count_ = 0;
}

}  // namespace horde
