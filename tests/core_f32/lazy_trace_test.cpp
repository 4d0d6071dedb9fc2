// The float build of LazyTrace (the one users run; its histogram bins come from float bits)
// agrees bit for bit with SparseTrace where every operation is exact (dyadic numbers).
#include <gtest/gtest.h>

#include "../core/lazy_trace_bursts.h"
#include "../core/lazy_trace_renormalisation.h"

namespace horde {
namespace {

TEST(LazyTraceFloat, MatchesSparseTraceBitForBitOnTiedBursts) {
  static_assert(sizeof(Real) == 4, "this test checks the float build");
  EXPECT_GT(test::compare_dyadic_bursts(TraceKind::accumulating, 50, 0.01f, 5), 10000u);
  EXPECT_GT(test::compare_dyadic_bursts(TraceKind::replacing, 50, 0.01f, 6), 10000u);
  EXPECT_GT(test::compare_dyadic_bursts(TraceKind::accumulating, 200, 0, 7), 1000u);
}

// The float build renormalises at 2^-24 (bins from float bits): the power-of-two shift, and the
// fallback flush when an entry is exactly 0, deliver every deferred update.
TEST(LazyTraceFloat, RenormalisesWithoutFlushingAndKeepsEveryPendingUpdate) {
  const test::RenormalisationRun shifted = test::renormalise_with_pending_updates(false);
  const test::RenormalisationRun flushed = test::renormalise_with_pending_updates(true);
  EXPECT_GE(shifted.renormalisations, 2);  // 0.6^100 = 2^-73.7: one each time the scale falls 25 octaves
  EXPECT_GE(flushed.renormalisations, 2);
  EXPECT_EQ(shifted.early_flushes_of_1, 0u);
  EXPECT_EQ(flushed.early_flushes_of_1, static_cast<std::size_t>(flushed.renormalisations));
  for (const test::RenormalisationRun* run : {&shifted, &flushed}) {
    EXPECT_NEAR(run->applied[1], run->expected[1], 1e-5 * run->expected[1]);
    EXPECT_NEAR(run->applied[2], run->expected[2], 1e-5 * run->expected[2]);
  }
}

}  // namespace
}  // namespace horde
