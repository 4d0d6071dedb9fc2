// A long decay through several renormalisations of LazyTrace's scale, with pending updates,
// used by the double and the float test builds: every deferred update must arrive in full,
// and only the fallback (an entry whose value is exactly zero) may flush at a renormalisation.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>

#include "core/learners/lazy_trace.h"

namespace horde::test {

struct RenormalisationRun {
  double applied[4] = {};       // Σ of the flushed pending updates, per index
  double expected[4] = {};      // Σ_t a_t·e_i(t), computed in double
  std::size_t early_flushes_of_1 = 0;  // flushes of index 1 (added once, never again) before the final flush_all
  int renormalisations = 0;     // steps at which the scale jumped up
};

// 100 steps of decay(0.6): index 1 is added once at the start, index 2 every step, and with
// `zero_entry` index 3 is added and cancelled (stored exactly 0); accumulate(a_t) each step.
inline RenormalisationRun renormalise_with_pending_updates(bool zero_entry) {
  struct Recorder {
    RenormalisationRun* run;
    bool done = false;
    void flush(Index i, double pending) {
      run->applied[i] += pending;
      if (i == 1 && !done) ++run->early_flushes_of_1;
    }
    void dropped(Index, Real) {}
    void rescaled(Real) {}
    void cleared() {}
  };
  RenormalisationRun run;
  Recorder recorder{&run};
  TraceParams params;
  params.cap = 100;
  params.threshold = 0;
  LazyTrace e(4, params);
  const Real factor = Real(0.6);
  double e1 = 0, e2 = 0;
  for (int t = 0; t < 100; ++t) {
    const Real scale_before = e.scale();
    e.decay(factor, recorder);
    if (t > 0 && e.scale() > scale_before) ++run.renormalisations;
    e1 *= factor;
    e2 = e2 * factor + 1;
    if (t == 0) {
      e.add(1, 1, recorder);
      e1 = 1;
      if (zero_entry) {
        e.add(3, 1, recorder);
        e.add(3, -1, recorder);
      }
    }
    e.add(2, 1, recorder);
    e.settle(recorder);
    const double a = 1 + 0.01 * t;
    e.accumulate(a);
    run.expected[1] += a * e1;
    run.expected[2] += a * e2;
  }
  recorder.done = true;
  e.flush_all(recorder);
  return run;
}

}  // namespace horde::test
