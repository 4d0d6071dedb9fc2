// SharedTrace: K trace columns over one index set, each column behaving as its own LazyTrace
// (decay, threshold, cap per column, ties to the lower index), and the change reports a lazy
// bank syncs its weights from. Values are hand-computed.
#include "core/banks/shared_trace.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/check.h"
#include "core/learners/lazy_trace.h"
#include "core/rng.h"

namespace horde {
namespace {

SparseVector features(std::initializer_list<Index> indices) {
  SparseVector phi(indices.size());
  for (Index i : indices) phi.push(i);
  return phi;
}

// The report of feature i in the last step, or -1.
int report_of(const SharedTrace& t, Index i) {
  const TraceChanges& c = t.changes();
  for (std::size_t r = 0; r < c.size(); ++r)
    if (c.index[r] == i) return static_cast<int>(r);
  return -1;
}

TEST(SharedTrace, ColumnsDecayAndAccumulateIndependently) {
  SharedTrace t(10, 2, TraceParams{100, 0, TraceKind::accumulating});
  const Real decay1[2] = {0.5, 0.25}, add1[2] = {1, 2};
  t.decay_and_add(decay1, features({3, 7}), add1);
  const Real decay2[2] = {0.5, 0.25}, add2[2] = {1, 0};  // column 1 adds nothing this step
  t.decay_and_add(decay2, features({3}), add2);
  EXPECT_DOUBLE_EQ(t.value_at(3, 0), 1.5);   // 0.5·1 + 1
  EXPECT_DOUBLE_EQ(t.value_at(7, 0), 0.5);
  EXPECT_DOUBLE_EQ(t.value_at(3, 1), 0.5);   // 0.25·2
  EXPECT_DOUBLE_EQ(t.value_at(7, 1), 0.5);
  EXPECT_EQ(t.size(), 2u);
  EXPECT_EQ(t.column_size(0), 2u);
}

TEST(SharedTrace, ZeroDecayClearsOnlyItsColumn) {
  SharedTrace t(10, 2, TraceParams{100, 0, TraceKind::accumulating});
  const Real decay[2] = {1, 1}, add[2] = {1, 1};
  t.decay_and_add(decay, features({1, 2}), add);
  const Real cut[2] = {0, 0.5}, none[2] = {0, 0};
  t.decay_and_add(cut, features({}), none);
  EXPECT_EQ(t.column_size(0), 0u);
  EXPECT_DOUBLE_EQ(t.value_at(1, 1), 0.5);
  EXPECT_TRUE(t.restarted(0));
  EXPECT_FALSE(t.restarted(1));
  const Real cut_all[2] = {0.5, 0};
  t.decay_and_add(cut_all, features({}), none);
  EXPECT_EQ(t.size(), 0u);  // no column holds an index: the shared entries go
}

TEST(SharedTrace, ThresholdAndCapActPerColumnWithTiesToTheLowerIndex) {
  // Column 0 decays slowly, column 1 fast; cap 4, threshold 0.05.
  SharedTrace t(10, 2, TraceParams{4, 0.05, TraceKind::accumulating});
  const Real decay[2] = {0.9, 0.1}, add[2] = {1, 1};
  t.decay_and_add(decay, features({4, 5}), add);
  t.decay_and_add(decay, features({6, 8}), add);  // column 0: 4, 5 at 0.9; 6, 8 at 1
  EXPECT_DOUBLE_EQ(t.value_at(4, 1), 0.1);
  // Step 3: column 1's 4 and 5 fall to 0.01 < 0.05 and go; column 0 holds 4, 5 (0.81), 6, 8
  // (0.9) and 9 (1): one too many, and of the tied 4 and 5 the higher index goes.
  t.decay_and_add(decay, features({9}), add);
  EXPECT_EQ(t.value_at(4, 1), 0.0);
  EXPECT_DOUBLE_EQ(t.value_at(4, 0), 0.81);
  EXPECT_EQ(t.value_at(5, 0), 0.0);
  EXPECT_EQ(t.position(5), -1);  // held by neither column: the shared entry goes
  EXPECT_EQ(t.column_size(0), 4u);
  EXPECT_EQ(t.column_size(1), 3u);  // 6, 8 at 0.1 and 9 at 1
  // Steps 4 and 5 add a large value to column 0 only: first 4 (0.405) goes, then 6 and 8 tie
  // at 0.225 and 8 goes. Column 1 does not decay and keeps 6 and 8.
  const Real decay2[2] = {0.5, 1}, add2[2] = {1, 0};
  t.decay_and_add(decay2, features({2}), add2);
  EXPECT_EQ(t.value_at(4, 0), 0.0);
  t.decay_and_add(decay2, features({3}), add2);
  EXPECT_EQ(t.value_at(8, 0), 0.0);
  EXPECT_NEAR(t.value_at(6, 0), 0.225, 1e-12);
  EXPECT_NEAR(t.value_at(8, 1), 0.1, 1e-12);
  EXPECT_EQ(t.evictions(), 3u);
}

TEST(SharedTrace, ReplacingTraceSetsTheValue) {
  SharedTrace t(10, 1, TraceParams{100, 0, TraceKind::replacing});
  const Real decay[1] = {0.5}, add[1] = {2};
  t.decay_and_add(decay, features({1}), add);
  t.decay_and_add(decay, features({1}), add);
  EXPECT_DOUBLE_EQ(t.value_at(1, 0), 2.0);
}

TEST(SharedTrace, ReportsChangedRowsWithTheirValuesBeforeAndAfter) {
  SharedTrace t(10, 2, TraceParams{100, 0.1, TraceKind::accumulating}, /*report_age=*/3);
  const Real decay[2] = {1, 0.5}, add[2] = {1, 1};
  t.decay_and_add(decay, features({1, 2}), add);  // step 1: both rows new
  ASSERT_EQ(t.changes().size(), 2u);
  EXPECT_EQ(t.changes().since[0], 1u);
  EXPECT_EQ(t.changes().before[0], 0.0);
  EXPECT_EQ(t.changes().after[0], 1.0);
  t.decay_and_add(decay, features({1}), add);  // step 2: row 1 changes, row 2 keeps its stored values
  ASSERT_EQ(t.changes().size(), 1u);
  EXPECT_EQ(t.changes().index[0], 1u);
  EXPECT_EQ(t.changes().since[0], 1u);
  const Real none[2] = {0, 0};
  t.decay_and_add(decay, features({}), none);  // step 3: nothing changes
  EXPECT_EQ(t.changes().size(), 0u);
  t.decay_and_add(decay, features({}), none);  // step 4: row 2, last reported at step 1, is 3 steps old
  const int r = report_of(t, 2);
  ASSERT_GE(r, 0);
  EXPECT_EQ(t.changes().since[static_cast<std::size_t>(r)], 1u);
  // Column 1 of row 2 is 0.5^3 = 0.125 (stored 1, scale 0.125): above the threshold, unchanged.
  EXPECT_EQ(t.changes().before[2 * static_cast<std::size_t>(r) + 1], t.changes().after[2 * static_cast<std::size_t>(r) + 1]);
  t.decay_and_add(decay, features({}), none);  // step 5: column 1 falls to 0.0625 < 0.1
  const int dropped = report_of(t, 2);
  ASSERT_GE(dropped, 0);
  EXPECT_EQ(t.changes().after[2 * static_cast<std::size_t>(dropped) + 1], 0.0);
  EXPECT_DOUBLE_EQ(t.value_at(2, 0), 1.0);
}

TEST(SharedTrace, EachColumnMatchesALazyTrace) {
  // Three columns with different decays (0 sometimes), adds, a cap and a threshold, against
  // three LazyTraces on the same stream: the same live entries, the same values to rounding.
  const TraceParams params{12, 1e-3, TraceKind::accumulating};
  SharedTrace shared(50, 3, params);
  std::vector<LazyTrace> refs(3, LazyTrace(50, params));
  Rng rng(3);
  for (int t = 0; t < 3000; ++t) {
    SparseVector phi(4);
    for (int n = 0; n < 4; ++n) {
      const auto i = static_cast<Index>(rng.below(50));
      bool seen = false;
      for (std::size_t p = 0; p < phi.size(); ++p) seen = seen || phi.index(p) == i;
      if (!seen) phi.push(i);
    }
    Real decay[3], add[3];
    for (std::size_t k = 0; k < 3; ++k) {
      decay[k] = rng.bernoulli(0.05) ? Real(0) : Real(0.3 + 0.35 * static_cast<double>(k)) * Real(rng.uniform(0.5, 1.5));
      add[k] = Real(rng.uniform(0, 2));
      refs[k].decay(decay[k]);
      refs[k].add(phi, add[k]);
      refs[k].settle();
    }
    shared.decay_and_add(decay, phi, add);
    for (std::size_t k = 0; k < 3; ++k) {
      ASSERT_EQ(shared.column_size(k), refs[k].size()) << "step " << t << " column " << k;
      for (Index i = 0; i < 50; ++i) {
        ASSERT_EQ(shared.value_at(i, k) != 0, refs[k].value_at(i) != 0) << "step " << t << " index " << i;
        ASSERT_NEAR(shared.value_at(i, k), refs[k].value_at(i), 1e-12 * std::abs(refs[k].value_at(i)));
      }
    }
  }
  EXPECT_GT(shared.evictions(), 100u);
}

TEST(SharedTrace, RejectsBadParameters) {
  try {
    SharedTrace t(10, 0, TraceParams{});
    FAIL();
  } catch (const InvalidParameter& e) {
    EXPECT_STREQ(e.what(), "SharedTrace: columns = 0: expected an integer >= 1");
  }
  EXPECT_THROW(SharedTrace(10, 1, TraceParams{0, 0, TraceKind::accumulating}), InvalidParameter);
}

}  // namespace
}  // namespace horde
