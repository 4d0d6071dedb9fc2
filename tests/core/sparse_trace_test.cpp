#include "core/sparse_trace.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/check.h"

namespace horde {
namespace {

SparseVector features(std::initializer_list<std::pair<Index, Real>> entries) {
  SparseVector v(entries.size());
  for (auto [i, x] : entries) v.push(i, x);
  return v;
}

TEST(SparseTrace, AccumulatingAddsAndDecays) {
  SparseTrace e(10, 100, 0);
  e.add(features({{1, 1}, {2, 1}}), 0.5);
  e.scale_and_add(0.8, features({{2, 1}, {3, 2}}), 1.0);
  EXPECT_DOUBLE_EQ(e.value_at(1), 0.4);
  EXPECT_DOUBLE_EQ(e.value_at(2), 0.4 + 1.0);
  EXPECT_DOUBLE_EQ(e.value_at(3), 2.0);
  EXPECT_DOUBLE_EQ(e.value_at(4), 0.0);
  EXPECT_EQ(e.size(), 3u);
  std::vector<Real> w(10, 1);
  EXPECT_DOUBLE_EQ(e.dot(w.data()), 3.8);
  e.add_scaled_to(2, w.data());
  EXPECT_DOUBLE_EQ(w[2], 1 + 2 * 1.4);
}

TEST(SparseTrace, ReplacingOverwritesActiveEntries) {
  SparseTrace e(10, 100, 0, TraceKind::replacing);
  e.add(features({{1, 1}}), 1.0);
  e.scale_and_add(0.5, features({{1, 1}, {2, 1}}), 1.0);
  EXPECT_DOUBLE_EQ(e.value_at(1), 1.0);  // replaced, not 1.5
  EXPECT_DOUBLE_EQ(e.value_at(2), 1.0);
}

TEST(SparseTrace, CapKeepsTheLargestMagnitudes) {
  SparseTrace e(100, 3, 0);
  // Magnitudes 5, 1, 4, 2, 3 (one negative): the three largest are indices 10, 30, 50.
  e.add(features({{10, 5}, {20, 1}, {30, -4}, {40, 2}, {50, 3}}), 1.0);
  EXPECT_EQ(e.size(), 3u);
  EXPECT_DOUBLE_EQ(e.value_at(10), 5);
  EXPECT_DOUBLE_EQ(e.value_at(30), -4);
  EXPECT_DOUBLE_EQ(e.value_at(50), 3);
  EXPECT_DOUBLE_EQ(e.value_at(20), 0);
  EXPECT_DOUBLE_EQ(e.value_at(40), 0);
  EXPECT_EQ(e.evictions(), 2u);
  // An evicted index can come back and the lookup table stays consistent.
  e.add_entry(20, 10);
  EXPECT_DOUBLE_EQ(e.value_at(20), 10);
  EXPECT_DOUBLE_EQ(e.value_at(50), 0);
  EXPECT_EQ(e.size(), 3u);
}

TEST(SparseTrace, ThresholdDropsSmallEntriesOnDecay) {
  SparseTrace e(10, 100, 0.1);
  e.add(features({{1, 1}, {2, 0.15}}), 1.0);
  e.scale(0.5);  // 0.5 stays, 0.075 < 0.1 is dropped
  EXPECT_EQ(e.size(), 1u);
  EXPECT_DOUBLE_EQ(e.value_at(1), 0.5);
  EXPECT_DOUBLE_EQ(e.value_at(2), 0.0);
}

TEST(SparseTrace, ScaleByZeroAndClearEmptyIt) {
  SparseTrace e(10, 100, 0);
  e.add(features({{1, 1}, {2, 1}}), 1.0);
  e.scale(0);
  EXPECT_EQ(e.size(), 0u);
  e.add(features({{3, 1}}), 1.0);
  e.clear();
  EXPECT_EQ(e.size(), 0u);
  EXPECT_DOUBLE_EQ(e.value_at(3), 0.0);
}

TEST(SparseTrace, RejectsBadParameters) {
  EXPECT_THROW(SparseTrace(0, 10), InvalidParameter);
  EXPECT_THROW(SparseTrace(10, 0), InvalidParameter);
  try {
    SparseTrace(10, 10, -1);
    FAIL();
  } catch (const InvalidParameter& e) {
    EXPECT_STREQ(e.what(), "SparseTrace: threshold = -1: expected a finite value >= 0");
  }
}

}  // namespace
}  // namespace horde
