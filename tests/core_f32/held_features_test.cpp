// The float build of GTD(λ)'s held path (core/learners/held_features.h), the one users run: its
// sums are doubles, its weights and released trace values floats, and its cut floor works on
// float bins. Against the double reference, to float accuracy.
#include <gtest/gtest.h>

#include <string>

#include "tests/core/reference_gtd.h"

namespace horde {
namespace {

class FloatGTDLambdaHeld : public ::testing::TestWithParam<test::HeldCase> {};

TEST_P(FloatGTDLambdaHeld, MatchesReference) {
  static_assert(sizeof(Real) == 4, "this test checks the float build");
  test::expect_held_gtd_matches_reference(GetParam(), 2e-4);
}

INSTANTIATE_TEST_SUITE_P(Cases, FloatGTDLambdaHeld,
                         ::testing::Values(test::HeldCase{"CapAndThreshold", 25, 1e-3, true, false},
                                           test::HeldCase{"CapBinary", 25, 0, false, false},
                                           test::HeldCase{"TraceReadEveryStep", 25, 1e-3, true, true},
                                           test::HeldCase{"ThresholdReachesStayingEntries", 25, 0.3, true, false}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace horde
