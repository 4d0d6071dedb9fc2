// LazyTrace's decay and renormalisation (core/learners/lazy_trace.h has the class). Decay is
// O(1): it multiplies the scale of e_i = scale·stored_i. Stored values are renormalised when the
// scale leaves [2^-R, 2^R], which also bounds the cancellation in S − mark (lazy_trace_storage.h)
// to ~2^R ulps of S (a double): R = 24 in the float build, an error of ~2^-29 relative, below
// float's 2^-24, and a renormalisation only every ~37 steps at γλ = 0.64; R = 12 in the double
// build, ~1e-12 relative. A renormalisation multiplies the stored values by a power of two 2^p
// and S − mark by 2^-p (S restarts at 0), which keeps every value and every pending update to
// the bit, so it flushes nothing; only entries outside the normal range of the bins (exactly 0,
// subnormal, NaN, infinite) make it flush everything and rescale by the whole scale instead.
// Every kResetEvery steps S restarts at 0 after a flush, which bounds its growth.
// Included at the end of lazy_trace.h: the template bodies (the rest is in lazy_trace_decay.cpp).
#pragma once

#include <algorithm>

#include "core/learners/lazy_trace.h"

namespace horde {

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


}  // namespace horde
