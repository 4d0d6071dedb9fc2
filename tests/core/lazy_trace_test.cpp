#include "core/learners/lazy_trace.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <map>
#include <utility>
#include <vector>

#include "core/check.h"
#include "core/rng.h"
#include "core/sparse_trace.h"
#include "lazy_trace_bursts.h"
#include "lazy_trace_renormalisation.h"

namespace horde {
namespace {

SparseVector features(std::initializer_list<std::pair<Index, Real>> entries) {
  SparseVector v(entries.size());
  for (auto [i, x] : entries) v.push(i, x);
  return v;
}

TraceParams params(std::size_t cap, Real threshold, TraceKind kind = TraceKind::accumulating) {
  TraceParams p;
  p.cap = cap;
  p.threshold = threshold;
  p.kind = kind;
  return p;
}

// One step of the learners' protocol.
void step(LazyTrace& e, Real factor, const SparseVector& phi, Real c) {
  e.decay(factor);
  e.add(phi, c);
  e.settle();
}

TEST(LazyTrace, AccumulatesAndDecaysLikeTheEquations) {
  LazyTrace e(10, params(100, 0));
  step(e, 0.9, features({{1, 1}, {2, 1}}), 0.5);  // e = 0.5 φ
  step(e, 0.8, features({{2, 1}, {3, 2}}), 1.0);  // e = 0.8 e + φ
  EXPECT_NEAR(e.value_at(1), 0.4, 1e-15);
  EXPECT_NEAR(e.value_at(2), 1.4, 1e-15);
  EXPECT_NEAR(e.value_at(3), 2.0, 1e-15);
  EXPECT_EQ(e.value_at(4), 0.0);
  EXPECT_EQ(e.size(), 3u);
  std::vector<Real> w(10, 1);
  w[3] = 2;
  EXPECT_NEAR(e.dot(w.data()), 0.4 + 1.4 + 4.0, 1e-14);
  double sum = 0;
  e.for_each([&](Index, Real v) { sum += v; });
  EXPECT_NEAR(sum, 3.8, 1e-14);
}

TEST(LazyTrace, ReplacingOverwritesActiveEntries) {
  LazyTrace e(10, params(100, 0, TraceKind::replacing));
  step(e, 1, features({{1, 1}}), 1.0);
  step(e, 0.5, features({{1, 1}, {2, 1}}), 1.0);
  EXPECT_NEAR(e.value_at(1), 1.0, 1e-15);  // replaced, not 1.5
  EXPECT_NEAR(e.value_at(2), 1.0, 1e-15);
}

TEST(LazyTrace, ZeroFactorClears) {
  LazyTrace e(10, params(100, 0));
  step(e, 1, features({{1, 1}, {2, 1}}), 1.0);
  step(e, 0, features({{3, 1}}), 2.0);
  EXPECT_EQ(e.size(), 1u);
  EXPECT_EQ(e.value_at(1), 0.0);
  EXPECT_EQ(e.value_at(3), 2.0);
}

TEST(LazyTrace, CapKeepsTheLargestMagnitudesAndTheLowerIndexOnTies) {
  LazyTrace e(100, params(3, 0));
  step(e, 1, features({{10, 5}, {20, 1}, {30, -4}, {40, 2}, {50, 3}}), 1.0);
  EXPECT_EQ(e.size(), 3u);
  EXPECT_DOUBLE_EQ(e.value_at(10), 5);
  EXPECT_DOUBLE_EQ(e.value_at(30), -4);
  EXPECT_DOUBLE_EQ(e.value_at(50), 3);
  EXPECT_EQ(e.evictions(), 2u);
  // Four equal magnitudes for three places: the highest index (40) goes.
  LazyTrace t(100, params(3, 0));
  step(t, 1, features({{40, 1}, {10, -1}, {30, 1}, {20, 1}}), 1.0);
  EXPECT_EQ(t.size(), 3u);
  EXPECT_EQ(t.value_at(40), 0.0);
  EXPECT_EQ(t.value_at(10), -1.0);
  EXPECT_EQ(t.value_at(20), 1.0);
  EXPECT_EQ(t.value_at(30), 1.0);
}

// A step may stage more entries than the room a trace makes at construction (cap + 8192):
// one by one (add) and through an actor's gradient rows. The staging arrays grow, and the cap
// still keeps the largest magnitudes, ties to the lower index.
TEST(LazyTrace, StagesMoreEntriesInOneStepThanItsInitialRoom) {
  constexpr Index kMemory = 40000;
  LazyTrace e(kMemory, params(5, 0));
  e.decay(1);
  for (Index i = 0; i < 20000; ++i) e.add(i, i == 12345 ? Real(3) : Real(1));
  e.settle();
  EXPECT_EQ(e.size(), 5u);
  EXPECT_EQ(e.evictions(), 19995u);
  EXPECT_EQ(e.value_at(12345), 3.0);
  for (Index i = 0; i < 4; ++i) EXPECT_EQ(e.value_at(i), 1.0) << i;
  EXPECT_EQ(e.value_at(4), 0.0);
  // 1500 rows of 12 actions, 18000 fresh entries of one magnitude: none is a sure loser, so all
  // are staged, beyond the room (5 + 8192) that the trace made.
  constexpr Index kActions = 12;
  SparseVector rows(1500);
  for (Index r = 0; r < 1500; ++r) rows.push(2000 + r, 1);
  Real g[kActions];
  for (Index b = 0; b < kActions; ++b) g[b] = b % 2 == 0 ? Real(0.5) : Real(-0.5);
  LazyTrace a(static_cast<std::size_t>(3500) * kActions, params(5, 0));
  NoTraceListener quiet;
  a.decay(1);
  a.add_gradient_rows(rows, kActions, 1, g, quiet);
  a.settle();
  EXPECT_EQ(a.size(), 5u);
  EXPECT_EQ(a.evictions(), 17995u);
  for (Index b = 0; b < 5; ++b) EXPECT_EQ(a.value_at(2000 * kActions + b), g[b]) << b;  // the lowest indices
  EXPECT_EQ(a.value_at(2000 * kActions + 5), 0.0);
}

TEST(LazyTrace, ThresholdDropsDecayedEntriesButKeepsFreshOnes) {
  LazyTrace e(10, params(100, 0.1));
  step(e, 1, features({{1, 1}, {2, 0.05}}), 1.0);  // 0.05 is fresh: kept this step (as SparseTrace)
  EXPECT_EQ(e.size(), 2u);
  step(e, 0.5, features({{3, 1}}), 1.0);  // 1 -> 0.5 kept, 0.05 -> 0.025 dropped
  EXPECT_EQ(e.size(), 2u);
  EXPECT_EQ(e.value_at(2), 0.0);
  EXPECT_DOUBLE_EQ(e.value_at(1), 0.5);
  // A dead entry that is added again restarts from the new value (it was dropped on decay).
  step(e, 0.15, features({{1, 1}}), 1.0);  // 0.5*0.15 = 0.075 < 0.1: dead, then + 1
  EXPECT_DOUBLE_EQ(e.value_at(1), 1.0);
  EXPECT_DOUBLE_EQ(e.value_at(3), 0.15);  // untouched but 0.15 >= 0.1: kept
}

TEST(LazyTrace, RejectsBadParameters) {
  EXPECT_THAT([] { LazyTrace(0, TraceParams{}); },
              testing::ThrowsMessage<InvalidParameter>(testing::HasSubstr("LazyTrace: memory = 0: expected an integer >= 1")));
  EXPECT_THAT([] { LazyTrace(10, params(0, 0)); },
              testing::ThrowsMessage<InvalidParameter>(testing::HasSubstr("LazyTrace trace: cap = 0")));
  EXPECT_THAT([] { LazyTrace(10, params(5, -1)); },
              testing::ThrowsMessage<InvalidParameter>(testing::HasSubstr("threshold = -1: expected a finite value >= 0")));
}

// The same random steps through SparseTrace (the specification) and LazyTrace agree entry by
// entry, with the cap and the threshold both active, overlapping features and ties.
// Returns the evictions so that a caller can check the cap was exercised.
std::uint64_t compare_with_sparse_trace(TraceKind kind, std::size_t cap, Real threshold, int steps, std::uint64_t seed) {
  constexpr Index kMemory = 400;
  SparseTrace reference(kMemory, cap, threshold, kind);
  LazyTrace lazy(kMemory, params(cap, threshold, kind));
  Rng rng(seed);
  SparseVector phi(60);
  std::vector<Index> active(40);
  for (auto& i : active) i = static_cast<Index>(rng.below(kMemory));
  for (int t = 0; t < steps; ++t) {
    // Random-walk features: replace a fifth of the indices; values binary or graded.
    for (auto& i : active)
      if (rng.bernoulli(0.2)) i = static_cast<Index>(rng.below(kMemory));
    phi.clear();
    std::vector<bool> seen(kMemory, false);
    for (Index i : active) {
      if (seen[i]) continue;
      seen[i] = true;
      phi.push(i, rng.bernoulli(0.5) ? Real(1) : static_cast<Real>(rng.uniform(-2, 2)));
    }
    const Real factor = rng.bernoulli(0.05) ? Real(0) : static_cast<Real>(rng.uniform(0.2, 1.6));
    const Real c = static_cast<Real>(rng.uniform(0.1, 2));
    reference.scale_and_add(factor, phi, c);
    step(lazy, factor, phi, c);
    if (lazy.size() != reference.size()) {
      ADD_FAILURE() << "step " << t << ": size " << lazy.size() << " != " << reference.size();
      return 0;
    }
    for (Index i = 0; i < kMemory; ++i) {
      if (std::abs(lazy.value_at(i) - reference.value_at(i)) > 1e-9 * (1 + std::abs(reference.value_at(i)))) {
        ADD_FAILURE() << "step " << t << " index " << i << ": " << lazy.value_at(i) << " != " << reference.value_at(i);
        return 0;
      }
    }
  }
  EXPECT_EQ(lazy.evictions(), reference.evictions());
  return lazy.evictions();
}

TEST(LazyTrace, MatchesSparseTraceAccumulating) {
  EXPECT_GT(compare_with_sparse_trace(TraceKind::accumulating, 120, 1e-3, 400, 1), 1000u);
}
TEST(LazyTrace, MatchesSparseTraceReplacing) {
  EXPECT_GT(compare_with_sparse_trace(TraceKind::replacing, 120, 1e-3, 400, 2), 1000u);
}
TEST(LazyTrace, MatchesSparseTraceWithoutThreshold) {
  EXPECT_GT(compare_with_sparse_trace(TraceKind::accumulating, 50, 0, 400, 3), 1000u);
}
TEST(LazyTrace, MatchesSparseTraceWithoutCapPressure) {
  EXPECT_EQ(compare_with_sparse_trace(TraceKind::accumulating, 1000, 1e-2, 400, 4), 0u);
}

TEST(LazyTrace, MatchesSparseTraceBitForBitOnTiedBursts) {
  using test::compare_dyadic_bursts;
  EXPECT_GT(compare_dyadic_bursts(TraceKind::accumulating, 50, 0.01, 5), 10000u);
  EXPECT_GT(compare_dyadic_bursts(TraceKind::replacing, 50, 0.01, 6), 10000u);
  EXPECT_GT(compare_dyadic_bursts(TraceKind::accumulating, 200, 0, 7), 1000u);
}

// Actor-sized steps (12 actions × up to 100 features, far above the cap) whose values lie in
// one histogram bin: with `distinct` = 12 values the cut bin is split by counting magnitudes,
// with 60 it has too many distinct magnitudes and falls back to the digit refinement. Values
// 1 + j/1024 and dyadic factors keep both implementations exact (double), so they agree bit
// for bit, ties by index included.
std::uint64_t compare_tie_clusters(Index distinct, std::uint64_t seed) {
  constexpr Index kStates = 400, kActions = 12;
  constexpr std::size_t kCap = 300;
  SparseTrace reference(kStates * kActions, kCap, 0);
  LazyTrace lazy(kStates * kActions, params(kCap, 0));
  Rng rng(seed);
  const Real factors[] = {0.5, 0.25, 1, 0.125, 0.5, 0};
  SparseVector phi(100 * kActions);
  std::vector<bool> used(kStates);
  for (int t = 0; t < 150; ++t) {
    phi.clear();
    used.assign(kStates, false);
    const Index features = static_cast<Index>(40 + rng.below(60));
    for (Index f = 0; f < features; ++f) {
      const Index state = static_cast<Index>(rng.below(kStates));
      if (used[state]) continue;
      used[state] = true;
      for (Index a = 0; a < kActions; ++a) {
        const Real magnitude = 1 + static_cast<Real>(rng.below(distinct)) / 1024;
        phi.push(state * kActions + a, rng.bernoulli(0.5) ? magnitude : -magnitude);
      }
    }
    const Real factor = factors[rng.below(6)];
    if (!test::step_both_and_compare(reference, lazy, factor, phi, t)) return 0;
  }
  EXPECT_EQ(lazy.evictions(), reference.evictions());
  return lazy.evictions();
}

TEST(LazyTrace, MatchesSparseTraceOnActorSizedTieClusters) {
  EXPECT_GT(compare_tie_clusters(12, 8), 50000u);  // few distinct magnitudes in the cut bin
  EXPECT_GT(compare_tie_clusters(60, 9), 50000u);  // too many: digit refinement
}

// Records what a LazyTrace asks its learner to apply.
struct RecordingListener {
  std::vector<std::pair<Index, double>> flushes;
  void flush(Index i, double pending) { flushes.emplace_back(i, pending); }
  void dropped(Index, Real) {}
  void rescaled(Real) {}
  void cleared() {}
};

// Records the listener calls of add_gradient_rows and settle: flushes in order, drops counted.
struct CountingListener {
  std::vector<std::pair<Index, double>> flushes;
  std::size_t drops = 0;
  void flush(Index i, double pending) { flushes.emplace_back(i, pending); }
  void dropped(Index, Real) { ++drops; }
  void rescaled(Real) {}
  void cleared() {}
};

// CountingListener without the drops, and saying so: add_gradient_rows then counts its
// evictions without visiting its losers.
struct QuietListener {
  static constexpr bool kIgnoresDrops = true;
  std::vector<std::pair<Index, double>> flushes;
  void flush(Index i, double pending) { flushes.emplace_back(i, pending); }
  void dropped(Index, Real) {}
  void rescaled(Real) {}
  void cleared() {}
};
static_assert(kIgnoresDrops<QuietListener> && !kIgnoresDrops<CountingListener>);

// add_gradient_rows against the add_row calls it stands for, over actor-like steps far above
// the cap (so that its shortcut drops most fresh entries): the same packed entries in the same
// order, the same pending updates, flushes and evictions. Some steps repeat a row or have
// zero values (no shortcut, or entries skipped). Returns how many fresh entries the shortcut
// dropped before settle(). A third trace, told that drops are ignored, must count the same
// evictions.
std::size_t compare_gradient_rows(TraceKind kind, Real threshold, std::uint64_t seed, Index kActions = 12) {
  constexpr Index kStates = 300;
  constexpr std::size_t kCap = 400;
  LazyTrace rows(kStates * kActions, params(kCap, threshold, kind));
  LazyTrace gradient(kStates * kActions, params(kCap, threshold, kind));
  LazyTrace quiet(kStates * kActions, params(kCap, threshold, kind));
  CountingListener by_rows, by_gradient;
  QuietListener by_quiet;
  Rng rng(seed);
  const Real factors[] = {0.5, 0.25, 1, 0.125, 0.75, 0};
  SparseVector psi(100);
  std::vector<Real> g(kActions), row(kActions);
  std::vector<bool> used(kStates);
  std::size_t shortcut_drops = 0;
  for (int t = 0; t < 400; ++t) {
    psi.clear();
    used.assign(kStates, false);
    const Index features = static_cast<Index>(40 + rng.below(50));
    for (Index f = 0; f < features; ++f) {
      const Index state = static_cast<Index>(rng.below(kStates));
      if (used[state] && t % 7 != 0) continue;  // every 7th step may repeat a row
      used[state] = true;
      const Real x = rng.bernoulli(0.05) ? Real(0) : (rng.bernoulli(0.8) ? Real(1) : Real(0.5));
      psi.push(state, x);
    }
    const Index action = static_cast<Index>(rng.below(kActions));
    for (Index b = 0; b < kActions; ++b)
      g[b] = (b == action ? Real(1) : Real(0)) - static_cast<Real>(rng.below(9)) / 64;  // π_b dyadic, some 0
    const Real c = t % 5 == 0 ? Real(1.5) : Real(1);
    const Real factor = factors[rng.below(6)];
    rows.decay(factor, by_rows);
    gradient.decay(factor, by_gradient);
    quiet.decay(factor, by_quiet);
    for (std::size_t k = 0; k < psi.size(); ++k) {
      for (Index b = 0; b < kActions; ++b) row[b] = (c * psi.value(k)) * g[b];
      rows.add_row(psi.index(k) * kActions, kActions, row.data(), by_rows);
    }
    const std::size_t drops_before = by_gradient.drops;
    gradient.add_gradient_rows(psi, kActions, c, g.data(), by_gradient);
    shortcut_drops += by_gradient.drops - drops_before;
    quiet.add_gradient_rows(psi, kActions, c, g.data(), by_quiet);
    rows.settle(by_rows);
    gradient.settle(by_gradient);
    quiet.settle(by_quiet);
    const double a = 0.01 * static_cast<double>(1 + rng.below(4));
    rows.accumulate(a);
    gradient.accumulate(a);
    quiet.accumulate(a);
    if (t % 3 == 0) {
      rows.flush_all(by_rows);
      gradient.flush_all(by_gradient);
      quiet.flush_all(by_quiet);
    }
    EXPECT_EQ(quiet.evictions(), rows.evictions()) << "step " << t;
    EXPECT_EQ(quiet.size(), rows.size()) << "step " << t;
    EXPECT_EQ(gradient.size(), rows.size()) << "step " << t;
    if (gradient.size() != rows.size()) return 0;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const Index i = rows.indices()[k];
      if (gradient.indices()[k] != i || gradient.stored()[k] != rows.stored()[k] ||
          gradient.pending(i) != rows.pending(i)) {
        ADD_FAILURE() << "step " << t << " entry " << k << ": index " << gradient.indices()[k] << " vs " << i
                      << ", stored " << gradient.stored()[k] << " vs " << rows.stored()[k];
        return 0;
      }
    }
    EXPECT_EQ(gradient.scale(), rows.scale());
  }
  EXPECT_EQ(gradient.evictions(), rows.evictions());
  EXPECT_EQ(by_gradient.flushes, by_rows.flushes);
  EXPECT_EQ(by_gradient.drops, by_rows.drops);
  EXPECT_EQ(by_quiet.flushes, by_rows.flushes);
  return shortcut_drops;
}

TEST(LazyTrace, GradientRowsMatchRowByRowAdds) {
  EXPECT_GT(compare_gradient_rows(TraceKind::accumulating, 0, 11), 50000u);     // the shortcut at work
  EXPECT_GT(compare_gradient_rows(TraceKind::accumulating, 1e-3, 12), 10000u);  // with a threshold
  EXPECT_EQ(compare_gradient_rows(TraceKind::replacing, 0, 13), 0u);            // replacing: no shortcut
  EXPECT_GT(compare_gradient_rows(TraceKind::accumulating, 0, 14, 5), 5000u);   // rows not a multiple of 4 wide
  EXPECT_EQ(compare_gradient_rows(TraceKind::accumulating, 0, 15, 33), 0u);     // wider than a row mask: no shortcut
}

// One step that decays e by factor and adds a at i and b at j.
void decay_and_add_two(LazyTrace& e, RecordingListener& l, Real factor, Index i, Real a, Index j, Real b) {
  e.decay(factor, l);
  e.add(i, a, l);
  e.add(j, b, l);
  e.settle(l);
}

TEST(LazyTrace, FlushAllAppliesEachPendingUpdateOnce) {
  LazyTrace e(10, params(100, 0));
  RecordingListener l;
  decay_and_add_two(e, l, 0.5, 3, 2.0, 7, -1.0);
  e.accumulate(0.25);  // pending_i = e_i · 0.25
  e.flush_all(l);
  ASSERT_EQ(l.flushes.size(), 2u);
  EXPECT_DOUBLE_EQ(l.flushes[0].second + l.flushes[1].second, (2.0 - 1.0) * 0.25);
  l.flushes.clear();
  e.flush(3, l);  // nothing left to apply, row or entry
  e.flush_row(0, 10, l);
  e.flush_row<4>(4, l);
  EXPECT_TRUE(l.flushes.empty());
  EXPECT_EQ(e.pending(3), 0.0);
  e.accumulate(0.5);  // new pending updates after the flush
  e.flush(3, l);
  ASSERT_EQ(l.flushes.size(), 1u);
  EXPECT_EQ(l.flushes[0].first, 3u);
  EXPECT_DOUBLE_EQ(l.flushes[0].second, 2.0 * 0.5);
  e.flush_row<4>(4, l);  // index 7
  ASSERT_EQ(l.flushes.size(), 2u);
  EXPECT_EQ(l.flushes[1].first, 7u);
  EXPECT_DOUBLE_EQ(l.flushes[1].second, -1.0 * 0.5);
}

// A flush_all right after a flush_all (an actor's step) skips the marks when they are all
// equal. Each way of bringing one entry up to date in between, and an entry stored at a later
// sum, makes the marks unequal: the second flush_all must then apply only what is left.
TEST(LazyTrace, FlushAllAfterPartialFlushesAppliesOnlyWhatIsLeft) {
  enum Between { kFlush, kFlushRow, kFlushRowOf4, kAdd, kInsert, kNothing };
  for (Between between : {kFlush, kFlushRow, kFlushRowOf4, kAdd, kInsert, kNothing}) {
    SCOPED_TRACE(static_cast<int>(between));
    LazyTrace e(16, params(100, 0));
    RecordingListener l;
    decay_and_add_two(e, l, 1, 3, 2.0, 9, -1.0);
    e.accumulate(0.25);
    e.flush_all(l);      // every mark at S = 0.25
    e.accumulate(0.5);   // S = 0.75
    double third = 2.0;  // entry 3's stored value for the last accumulate
    switch (between) {
      case kFlush: e.flush(3, l); break;
      case kFlushRow: e.flush_row(0, 8, l); break;
      case kFlushRowOf4: e.flush_row<4>(0, l); break;
      case kAdd:  // flushes 3, then changes it
        e.decay(1, l);
        e.add(3, 1.0, l);
        e.settle(l);
        third = 3.0;
        break;
      case kInsert:  // entry 12 stored with mark 0.75
        e.decay(1, l);
        e.add(12, 4.0, l);
        e.settle(l);
        break;
      case kNothing: break;
    }
    e.accumulate(1.0);  // S = 1.75
    e.flush_all(l);
    std::map<Index, double> applied;
    for (const auto& [i, pending] : l.flushes) applied[i] += pending;
    EXPECT_DOUBLE_EQ(applied[3], 2.0 * 0.75 + third * 1.0);
    EXPECT_DOUBLE_EQ(applied[9], -1.0 * 1.75);
    EXPECT_DOUBLE_EQ(applied[12], between == kInsert ? 4.0 : 0.0);
    EXPECT_EQ(e.pending(3), 0.0);
  }
}

TEST(LazyTrace, RenormalisesALongDecayWithoutLosingValues) {
  LazyTrace e(10, params(100, 0));
  step(e, 1, features({{1, 1}}), 1.0);
  double expected = 1;
  for (int t = 0; t < 300; ++t) {  // 0.5^300 would underflow a float scale; 2^-300 is fine in double
    step(e, 0.5, features({{2, 1}}), 1.0);
    expected *= 0.5;
  }
  EXPECT_NEAR(e.value_at(1) / expected, 1.0, 1e-12);
  EXPECT_NEAR(e.value_at(2), 2.0, 1e-12);  // 1 + 0.5 + 0.25 + ...
}

// Renormalising shifts the stored values, the marks and S by powers of two instead of
// flushing: the untouched entry 1 is flushed once, at the end, yet receives every update.
TEST(LazyTrace, RenormalisesWithoutFlushingAndKeepsEveryPendingUpdate) {
  const test::RenormalisationRun run = test::renormalise_with_pending_updates(false);
  EXPECT_GE(run.renormalisations, 5);  // 0.6^100 = 2^-73.7: one each time the scale falls 13 octaves
  EXPECT_EQ(run.early_flushes_of_1, 0u);
  EXPECT_NEAR(run.applied[1], run.expected[1], 1e-12 * run.expected[1]);
  EXPECT_NEAR(run.applied[2], run.expected[2], 1e-12 * run.expected[2]);
}

// An entry whose value is exactly 0 sits in a bin that does not move with a power-of-two
// factor: renormalisation then flushes everything and rescales by the whole scale, as before.
TEST(LazyTrace, RenormalisesAZeroEntryByFlushingFirst) {
  const test::RenormalisationRun run = test::renormalise_with_pending_updates(true);
  EXPECT_GE(run.renormalisations, 5);
  EXPECT_EQ(run.early_flushes_of_1, static_cast<std::size_t>(run.renormalisations));
  EXPECT_NEAR(run.applied[1], run.expected[1], 1e-12 * run.expected[1]);
  EXPECT_NEAR(run.applied[2], run.expected[2], 1e-12 * run.expected[2]);
  EXPECT_EQ(run.applied[3], 0.0);
}

}  // namespace
}  // namespace horde
