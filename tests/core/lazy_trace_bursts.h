// A comparison of LazyTrace with SparseTrace (the specification of trace semantics), used
// by the double and the float test builds.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>

#include "core/learners/lazy_trace.h"
#include "core/rng.h"
#include "core/sparse_trace.h"

namespace horde::test {

// One step of both traces (e = factor·e + phi, then threshold and cap); records a failure and
// returns false unless they then hold exactly the same values.
inline bool step_both_and_compare(SparseTrace& reference, LazyTrace& lazy, Real factor, const SparseVector& phi,
                                  int t) {
  reference.scale_and_add(factor, phi, 1);
  lazy.decay(factor);
  lazy.add(phi, 1);
  lazy.settle();
  if (lazy.size() != reference.size()) {
    ADD_FAILURE() << "step " << t << ": size " << lazy.size() << " != " << reference.size();
    return false;
  }
  for (Index i = 0; i < lazy.memory(); ++i) {
    if (lazy.value_at(i) != reference.value_at(i)) {
      ADD_FAILURE() << "step " << t << " index " << i << ": " << lazy.value_at(i) << " != " << reference.value_at(i);
      return false;
    }
  }
  return true;
}

// Off-PAC's actor pattern: every step adds A values per feature for many features (more than
// the cap), values drawn from a few distinct dyadic numbers (heavy ties), some indices twice
// in one step. Dyadic factors and values keep both implementations exact, so they must agree
// bit for bit.
inline std::uint64_t compare_dyadic_bursts(TraceKind kind, std::size_t cap, Real threshold, std::uint64_t seed) {
  constexpr Index kStates = 60, kActions = 6;
  SparseTrace reference(kStates * kActions, cap, threshold, kind);
  TraceParams p;
  p.cap = cap;
  p.threshold = threshold;
  p.kind = kind;
  LazyTrace lazy(kStates * kActions, p);
  Rng rng(seed);
  const Real factors[] = {0.5, 0.25, 1, 2, 0.125, 0};
  const Real values[] = {1, -0.5, 0.25, -0.125, 0.75, 0.0625};
  SparseVector phi(40 * kActions + 10);
  for (int t = 0; t < 300; ++t) {
    phi.clear();
    const Index features = static_cast<Index>(5 + rng.below(35));
    for (Index f = 0; f < features; ++f) {
      const Index state = static_cast<Index>(rng.below(kStates));
      for (Index a = 0; a < kActions; ++a) phi.push(state * kActions + a, values[rng.below(6)]);
    }
    for (int d = 0; d < 3; ++d) phi.push(static_cast<Index>(rng.below(kStates * kActions)), 0.5);  // repeats
    const Real factor = factors[rng.below(6)];
    if (!step_both_and_compare(reference, lazy, factor, phi, t)) return 0;
  }
  EXPECT_EQ(lazy.evictions(), reference.evictions());
  return lazy.evictions();
}

}  // namespace horde::test
