#include "core/sparse_vector.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace horde {
namespace {

TEST(SparseVector, DotAndScaledAddUseStoredValues) {
  SparseVector v(4);
  v.push(1, 2.0);
  v.push(3);  // binary feature: value 1
  std::vector<Real> w = {10, 20, 30, 40};
  EXPECT_DOUBLE_EQ(v.dot(w.data()), 2.0 * 20 + 40);
  v.add_scaled_to(0.5, w.data());
  EXPECT_EQ(w, (std::vector<Real>{10, 21, 30, 40.5}));
  EXPECT_DOUBLE_EQ(v.squared_norm(), 5.0);
  EXPECT_EQ(v.max_index(), 3u);
}

TEST(SparseVector, PushPastCapacityThrowsAndClearKeepsCapacity) {
  SparseVector v(1);
  v.push(0);
  EXPECT_THROW(v.push(1), std::length_error);
  v.clear();
  EXPECT_EQ(v.size(), 0u);
  EXPECT_EQ(v.capacity(), 1u);
  v.push(7);
  EXPECT_EQ(v.index(0), 7u);
}

TEST(SparseVector, MaxIndexFollowsPushClearAndCopy) {
  SparseVector v(4), copy(4);
  EXPECT_EQ(v.max_index(), 0u);
  v.push(9);
  v.push(2);  // smaller than the largest so far: the maximum stays
  EXPECT_EQ(v.max_index(), 9u);
  copy.copy_from(v);
  EXPECT_EQ(copy.max_index(), 9u);
  v.clear();  // a shorter vector after clear() must not keep the old maximum
  EXPECT_EQ(v.max_index(), 0u);
  v.push(4);
  EXPECT_EQ(v.max_index(), 4u);
  copy.copy_from(v);
  EXPECT_EQ(copy.max_index(), 4u);
}

TEST(SparseVector, SameEntriesComparesPairsInOrderBitForBit) {
  SparseVector a(4), b(8);  // capacities may differ
  a.push(3, 0.5);
  a.push(7, 1);
  b.push(3, 0.5);
  b.push(7, 1);
  EXPECT_TRUE(a.same_entries(b));
  b.push(9, 1);  // one more entry
  EXPECT_FALSE(a.same_entries(b));
  b.clear();
  b.push(7, 1);  // the same pairs in another order
  b.push(3, 0.5);
  EXPECT_FALSE(a.same_entries(b));
  SparseVector zero(1), negative_zero(1);
  zero.push(1, Real(0));
  negative_zero.push(1, -Real(0));
  EXPECT_FALSE(zero.same_entries(negative_zero));  // equal as numbers, not as bits
  EXPECT_TRUE(SparseVector(2).same_entries(SparseVector(5)));  // both empty
}

TEST(SparseVector, CopyFromRejectsTooManyEntries) {
  SparseVector big(3), small(2);
  big.push(1);
  big.push(2);
  big.push(3);
  EXPECT_THROW(small.copy_from(big), std::length_error);
  SparseVector copy(3);
  copy.copy_from(big);
  EXPECT_EQ(copy.size(), 3u);
  EXPECT_EQ(copy.index(2), 3u);
}

}  // namespace
}  // namespace horde
