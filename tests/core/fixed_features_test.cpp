#include "core/features/fixed_features.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/check.h"

namespace horde {
namespace {

std::vector<std::pair<Index, Real>> entries(const SparseVector& v) {
  std::vector<std::pair<Index, Real>> out;
  for (std::size_t k = 0; k < v.size(); ++k) out.emplace_back(v.index(k), v.value(k));
  return out;
}

// Baird's counterexample (Sutton & Barto 2nd ed. §11.2): upper states 0..5 have 2 at their
// own index and 1 at index 7; the lower state 6 has 1 at index 6 and 2 at index 7.
std::vector<std::vector<double>> baird_rows() {
  std::vector<std::vector<double>> rows(7, std::vector<double>(8, 0.0));
  for (std::size_t s = 0; s < 6; ++s) {
    rows[s][s] = 2;
    rows[s][7] = 1;
  }
  rows[6][6] = 1;
  rows[6][7] = 2;
  return rows;
}

template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

TEST(FixedFeatures, BairdTableGivesTheBooksVectors) {
  const FixedFeatures f(baird_rows());
  EXPECT_EQ(f.states(), 7u);
  EXPECT_EQ(f.memory(), 8u);
  EXPECT_EQ(f.active_count(), 2u);
  SparseVector phi = f.make_output();
  f.encode(0, phi);
  EXPECT_EQ(entries(phi), (std::vector<std::pair<Index, Real>>{{0, 2}, {7, 1}}));
  f.encode(4, phi);
  EXPECT_EQ(entries(phi), (std::vector<std::pair<Index, Real>>{{4, 2}, {7, 1}}));
  f.encode(6, phi);
  EXPECT_EQ(entries(phi), (std::vector<std::pair<Index, Real>>{{6, 1}, {7, 2}}));
  // w0 = (1, 1, 1, 1, 1, 1, 10, 1): v(upper) = 2 + 1 = 3, v(lower) = 10 + 2 = 12.
  const std::vector<Real> w = {1, 1, 1, 1, 1, 1, 10, 1};
  f.encode(3, phi);
  EXPECT_DOUBLE_EQ(phi.dot(w.data()), 3.0);
  f.encode(6, phi);
  EXPECT_DOUBLE_EQ(phi.dot(w.data()), 12.0);
}

TEST(FixedFeatures, ValueReadsTheDenseRow) {
  const FixedFeatures f(baird_rows());
  EXPECT_EQ(f.value(2, 2), 2.0);
  EXPECT_EQ(f.value(2, 7), 1.0);
  EXPECT_EQ(f.value(2, 3), 0.0);
  EXPECT_EQ(f.value(6, 6), 1.0);
}

TEST(FixedFeatures, RowsOfDifferentSparsity) {
  const FixedFeatures f(std::vector<std::vector<double>>{{0, 0, 0}, {1, -1, 0.5}});
  EXPECT_EQ(f.active_count(), 3u);
  SparseVector phi = f.make_output();
  f.encode(0, phi);
  EXPECT_TRUE(phi.empty());
  f.encode(1, phi);
  EXPECT_EQ(entries(phi), (std::vector<std::pair<Index, Real>>{{0, 1}, {1, -1}, {2, 0.5}}));
}

TEST(FixedFeatures, RejectsBadTables) {
  EXPECT_EQ(message_of([] { FixedFeatures(std::vector<std::vector<double>>{}); }), "FixedFeatures: rows.size() = 0: expected at least one state");
  EXPECT_EQ(message_of([] { FixedFeatures(std::vector<std::vector<double>>(1)); }), "FixedFeatures: rows[0].size() = 0: expected at least one feature");
  EXPECT_EQ(message_of([] { FixedFeatures(std::vector<std::vector<double>>{{1, 2}, {1, 2}, {1}}); }),
            "FixedFeatures: rows[2].size() = 1: expected 2 (the length of rows[0])");
  EXPECT_EQ(message_of([] { FixedFeatures(std::vector<std::vector<double>>{{1, 2}, {1, std::nan("")}}); }),
            "FixedFeatures: rows[1][1] = nan: expected a finite value");
  EXPECT_THROW(FixedFeatures(std::vector<std::vector<double>>{}), InvalidParameter);
}

TEST(FixedFeatures, RejectsBadCalls) {
  const FixedFeatures f(baird_rows());
  SparseVector phi = f.make_output();
  EXPECT_EQ(message_of([&] { f.encode(7, phi); }), "FixedFeatures::encode: state 7 is not below states = 7");
  EXPECT_EQ(message_of([&] { f.value(9, 0); }), "FixedFeatures::value: state 9 is not below states = 7");
  SparseVector small(1);
  EXPECT_EQ(message_of([&] { f.encode(0, small); }),
            "FixedFeatures::encode: output capacity 1 is below the 2 non-zero features of state 0");
}

}  // namespace
}  // namespace horde
