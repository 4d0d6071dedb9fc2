#include "core/features/dense_features.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/check.h"
#include "core/features/non_finite_input.h"

namespace horde {
namespace {

std::vector<std::pair<Index, Real>> entries(const SparseVector& v) {
  std::vector<std::pair<Index, Real>> out;
  for (std::size_t k = 0; k < v.size(); ++k) out.emplace_back(v.index(k), v.value(k));
  return out;
}

std::string error_of(const DenseFeaturesConfig& config) {
  try {
    DenseFeatures features(config);
  } catch (const InvalidParameter& e) {
    return e.what();
  }
  return "no error";
}

TEST(DenseFeatures, EntryKCarriesTheKthChosenInput) {
  const DenseFeatures f({.inputs = {2, 0}, .input_count = 3, .bias = true});
  EXPECT_EQ(f.active_count(), 3u);
  EXPECT_EQ(f.memory(), 3u);
  EXPECT_TRUE(f.has_bias());
  EXPECT_EQ(f.bias_index(), 2u);
  SparseVector phi = f.make_output();
  f.encode(std::vector<double>{0.5, -1, 3}, phi);
  EXPECT_EQ(entries(phi), (std::vector<std::pair<Index, Real>>{{0, 3}, {1, 0.5}, {2, 1}}));
}

TEST(DenseFeatures, KeepsZerosSoTheActiveCountIsConstant) {
  const DenseFeatures f({.inputs = {0, 1}, .input_count = 2});
  SparseVector phi = f.make_output();
  f.encode(std::vector<double>{0, -2.5}, phi);
  EXPECT_EQ(entries(phi), (std::vector<std::pair<Index, Real>>{{0, 0}, {1, -2.5}}));
  EXPECT_FALSE(f.has_bias());
}

TEST(DenseFeatures, BiasOnly) {
  const DenseFeatures f({.inputs = {}, .input_count = 0, .bias = true});
  SparseVector phi = f.make_output();
  f.encode(static_cast<const double*>(nullptr), phi);
  EXPECT_EQ(entries(phi), (std::vector<std::pair<Index, Real>>{{0, 1}}));
}

TEST(DenseFeatures, NonFiniteInputThrowsNamingTheInput) {
  const DenseFeatures f({.inputs = {0, 2}, .input_count = 3});
  SparseVector phi = f.make_output();
  try {
    f.encode(std::vector<double>{1, 2, std::nan("")}, phi);
    FAIL() << "expected NonFiniteInput";
  } catch (const NonFiniteInput& e) {
    EXPECT_EQ(e.input(), 2u);
    EXPECT_STREQ(e.what(), "DenseFeatures: input 2 = nan: a feature value must be finite");
  }
  try {
    f.encode(std::vector<double>{-std::numeric_limits<double>::infinity(), 2, 3}, phi);
    FAIL() << "expected NonFiniteInput";
  } catch (const NonFiniteInput& e) {
    EXPECT_EQ(e.input(), 0u);
    EXPECT_STREQ(e.what(), "DenseFeatures: input 0 = -inf: a feature value must be finite");
  }
  f.encode(std::vector<double>{1, std::nan(""), 3}, phi);  // input 1 is not used
  EXPECT_EQ(entries(phi), (std::vector<std::pair<Index, Real>>{{0, 1}, {1, 3}}));
}

TEST(DenseFeatures, RejectsBadParameters) {
  EXPECT_EQ(error_of({.inputs = {0, 3}, .input_count = 3}),
            "DenseFeatures: inputs[1] = 3: expected an index < input_count = 3");
  EXPECT_EQ(error_of({.inputs = {}, .input_count = 3, .bias = false}),
            "DenseFeatures: inputs.size() = 0 and bias = false: expected at least one feature");
}

TEST(DenseFeatures, RejectsATooSmallOutputOrInput) {
  const DenseFeatures f({.inputs = {0, 1}, .input_count = 2, .bias = true});
  SparseVector small(2);
  try {
    f.encode(std::vector<double>{1, 2}, small);
    FAIL() << "expected std::length_error";
  } catch (const std::length_error& e) {
    EXPECT_STREQ(e.what(), "DenseFeatures::encode: output capacity 2 is below the 3 features");
  }
  SparseVector phi = f.make_output();
  try {
    f.encode(std::vector<double>{1}, phi);
    FAIL() << "expected std::length_error";
  } catch (const std::length_error& e) {
    EXPECT_STREQ(e.what(), "DenseFeatures::encode: 1 inputs given, expected 2");
  }
}

}  // namespace
}  // namespace horde
