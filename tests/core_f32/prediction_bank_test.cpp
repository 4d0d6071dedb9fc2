// Demon banks against the per-demon reference learners in the float32 build users run: the
// same harness as tests/core/prediction_bank_test.cpp (every δ, prediction and weight of
// every combination), with a float tolerance on |bank − reference| / (1 + |reference|).
// Both sides round at every operation, in a different order (the lazy bank sums a demon's
// updates before applying them), so they differ by float rounding, not by an algorithmic
// difference. Measured (printed by each case): at most 9e-6 for TD and GTD, lazy or eager,
// and 8.5e-5 for emphatic TD, whose predictions reach ±90 so that δ, a difference of two of
// them, carries their absolute rounding (1e-6 relative to the predictions). Bound: 3e-4.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/core/bank_comparison.h"

namespace horde {
namespace {

using namespace bank_test;

constexpr double kFloatTolerance = 3e-4;

class FloatBankMatchesReference : public testing::TestWithParam<Case> {};

TEST_P(FloatBankMatchesReference, EveryPredictionAndWeight) {
  double worst = 0;
  compare(GetParam(), 500, 151, false, kFloatTolerance, &worst);
  std::printf("%s: largest difference %.3g\n", GetParam().name.c_str(), worst);
}

INSTANTIATE_TEST_SUITE_P(AllKinds, FloatBankMatchesReference, testing::ValuesIn(all_cases()),
                         [](const testing::TestParamInfo<Case>& info) { return info.param.name; });

TEST(FloatPredictionBank, LongEpisodesStayWithinTolerance) {
  // 3000 steps without a termination: the lazy sums are rebased and the scale renormalised
  // many times; rounding must not drift away from the reference.
  for (BankUpdate update : {BankUpdate::lazy, BankUpdate::eager}) {
    double worst = 0;
    compare({PredictionKind::gtd, {2, 2, 1, 2}, TraceParams{60, 1e-6, TraceKind::accumulating}, update, 1, "long"},
            3000, 100000, false, kFloatTolerance, &worst);
    std::printf("long %s: largest difference %.3g\n", update == BankUpdate::lazy ? "lazy" : "eager", worst);
  }
}

}  // namespace
}  // namespace horde
