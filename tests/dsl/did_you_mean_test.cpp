#include "dsl/did_you_mean.h"

#include <gtest/gtest.h>

namespace horde {
namespace {

TEST(EditDistance, CountsInsertionsDeletionsSubstitutionsAndSwaps) {
  EXPECT_EQ(edit_distance("lambda", "lambda"), 0u);
  EXPECT_EQ(edit_distance("lamda", "lambda"), 1u);     // one insertion
  EXPECT_EQ(edit_distance("lambdaa", "lambda"), 1u);   // one deletion
  EXPECT_EQ(edit_distance("lambdo", "lambda"), 1u);    // one substitution
  EXPECT_EQ(edit_distance("lmabda", "lambda"), 1u);    // one adjacent swap
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("GAMMA", "gamma"), 0u);      // case is ignored
}

TEST(ClosestMatch, OffersOnlyPlausibleTypos) {
  const std::vector<std::string> keys{"behaviour", "interest", "features", "lambda"};
  EXPECT_EQ(closest_match("lamda", keys), "lambda");
  EXPECT_EQ(closest_match("behavior", keys), "behaviour");
  EXPECT_EQ(closest_match("feature", keys), "features");
  EXPECT_FALSE(closest_match("gamma", keys).has_value());  // 5 letters allow 1 edit; lambda is 3 away
  EXPECT_FALSE(closest_match("x", {}).has_value());
}

TEST(ClosestMatch, PrefersTheNearestThenTheFirstListed) {
  EXPECT_EQ(closest_match("alpa", {"alpha_w", "alpha"}), "alpha");
  EXPECT_EQ(closest_match("ab", {"ac", "ad"}), "ac");
}

}  // namespace
}  // namespace horde
