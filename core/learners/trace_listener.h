// The listener protocol of LazyTrace (core/learners/lazy_trace.h): what the trace tells the
// learner that owns the weights. The trace defers the weight update θ += a·α·e; a listener is
// told to apply an entry's pending update just before the entry's stored value changes, before
// it leaves and before a renormalisation that cannot keep it exactly, so nothing is ever lost.
// A learner passes its own struct with these members (TracedWeights::Listener); a listener only
// points at the learner's state, so the trace may copy it (add_each does, to keep it in
// registers).
#pragma once

#include "core/real.h"
#include "core/sparse_vector.h"

namespace horde {

// The members every listener has. This one ignores everything (a trace used on its own, e.g. as
// a monitor's input, or in a test).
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

// The stored value of one entry before and after an add() (what a pass keeping Σ stored·w needs).
struct StoredChange {
  Real before;  // 0 for a new entry (and for a dead one that restarts)
  Real after;
};

}  // namespace horde
