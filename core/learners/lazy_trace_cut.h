// LazyTrace's eviction and the cut (core/learners/lazy_trace.h has the class). Entries new in a
// step are staged, not inserted, until settle() knows the cut: one that would be evicted at once
// costs only its staging. A histogram of log-magnitudes (trace_bins.h), updated where entries
// change, locates the cut bin; only that bin is ordered (when large: split by counting its
// distinct magnitudes if they are few, as an actor's are (magnitude_counts.h), else refined by a
// second histogram; then nth_element on what is left), those below it go without sorting, and
// the stored entries are scanned only when some of them may go (lazy_trace_cut.cpp).
// add_gradient_rows (an actor's adds) goes further: a first pass applies the adds to stored
// entries and counts the fresh ones into the histogram, which locates the cut bin over all
// entries; the second pass stages only the fresh entries that can survive: those below the cut
// bin, and those in it with more than cap entries known to be larger (bins above, larger fresh
// magnitudes), are sure losers (in Off-PAC most of its 12·289 gradient entries). Without that
// shortcut (a replacing trace, entries staged earlier in the step, stored entries that the
// threshold may drop, a row twice) it stages everything, as add_row does.
// Included at the end of lazy_trace.h: the template bodies.
#pragma once

#include <bit>
#include <cmath>
#include <cstring>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "core/learners/lazy_trace.h"

namespace horde {

template <class L>
void LazyTrace::add_gradient_rows(const SparseVector& rows, Index actions, Real c, const Real* g, L& listener) {
  const Index* idx = rows.indices();
  const Real* val = rows.values();
  const std::size_t n = rows.size();
  const bool may_filter = params_.kind == TraceKind::accumulating && staged_count_ == 0 &&
                          actions <= kMostRowActions &&
                          (params_.threshold == 0 || histogram_.count_up_to(bin_of(dead_below_)) == 0);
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
    magnitudes.count_into(histogram_, +1);
    keep_from = histogram_.lowest_bin_reaching(total - params_.cap);
    drop_up_to = sure_loser_magnitude(keep_from, total - histogram_.count_up_to(keep_from));
    magnitudes.count_into(histogram_, -1);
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
void LazyTrace::settle(L& listener) {
  select_dead();
  remove_doomed(listener);
  if (staged_count_ != 0) note_mark(accumulated_);  // every insertion below takes this mark
  if (index_.size() + staged_count_ > params_.cap) {
    select_evictions();
    // The evicted entries left φ long ago: their slots (and weights) are cache misses, started together.
    for (const std::uint32_t k : doomed_) {
      prefetch(index_[k]);
      if constexpr (kPrefetchesFlushes<L>) listener.prefetch_flush(index_[k]);
    }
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
