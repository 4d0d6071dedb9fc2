// The float build of LazyTrace (the one users run; its histogram bins come from float bits)
// agrees bit for bit with SparseTrace where every operation is exact (dyadic numbers).
#include <gtest/gtest.h>

#include "../core/lazy_trace_bursts.h"

namespace horde {
namespace {

TEST(LazyTraceFloat, MatchesSparseTraceBitForBitOnTiedBursts) {
  static_assert(sizeof(Real) == 4, "this test checks the float build");
  EXPECT_GT(test::compare_dyadic_bursts(TraceKind::accumulating, 50, 0.01f, 5), 10000u);
  EXPECT_GT(test::compare_dyadic_bursts(TraceKind::replacing, 50, 0.01f, 6), 10000u);
  EXPECT_GT(test::compare_dyadic_bursts(TraceKind::accumulating, 200, 0, 7), 1000u);
}

}  // namespace
}  // namespace horde
