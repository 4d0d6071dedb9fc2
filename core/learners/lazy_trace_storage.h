// LazyTrace's storage and deferred updates (core/learners/lazy_trace.h has the class):
//  - entries are stored as e_i = scale · stored_i in packed arrays (index, stored value, mark,
//    step last touched), found through a memory-sized slot table; entries new in a step are
//    staged until settle() (lazy_trace_cut.h);
//  - the weight update θ += a·e is O(1): accumulate(a) adds a·scale to a running sum S, and each
//    entry remembers S when its weights were last brought up to date (its mark), so θ_i lags
//    the truth by α·stored_i·(S − mark_i) (its "pending" update). The listener
//    (trace_listener.h) applies an entry's pending update just before its stored value changes
//    and before it leaves; reads of θ_i either flush first or add the pending part on the fly;
//  - after flush_all() nothing is pending until the next accumulate(): flushes return at once;
//    and until an entry is flushed on its own, the marks are all equal, so that the next
//    flush_all() (an actor's, every step) reads no marks.
// Included at the end of lazy_trace.h: the inline and template bodies of adds and flushes.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "core/learners/lazy_trace.h"

namespace horde {

[[gnu::always_inline]] inline void LazyTrace::StoredArrays::set(std::size_t k, Real old, Real updated) const noexcept {
  stored[k] = updated;
  touched[k] = step;
  const int before = bin_of(old), after = bin_of(updated);
  if (before != after) {
    histogram.count(before, -1);
    histogram.count(after, +1);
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


inline void LazyTrace::add_to_live(const StoredArrays& arrays, std::size_t k, Real value) const noexcept {
  const Real old = arrays.stored[k];
  arrays.set(k, old, old + value * inverse_scale_);  // as add() computes it
}


}  // namespace horde
