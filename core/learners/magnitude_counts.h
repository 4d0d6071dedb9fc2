// Entries counted per distinct magnitude, in a small open-addressing table hashed on the bits.
// LazyTrace (core/learners/lazy_trace.h) uses it where few distinct magnitudes are the rule: the
// cut bin's candidates (an actor's fresh entries share a dozen values ρ·π(b): split by
// magnitude instead of ordered) and add_gradient_rows' fresh entries (an actor's rows share a
// few dozen values x·g_b: counted into the histogram without being staged).
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/learners/trace_bins.h"
#include "core/real.h"

namespace horde {

struct MagnitudeCounts {
  static constexpr std::size_t kMost = 32, kSlots = 64;  // distinct magnitudes counted; table size
  struct Count {
    Real magnitude;
    std::uint32_t count;
  };
  Real magnitude[kSlots];
  std::uint32_t count[kSlots];  // entries of each magnitude
  bool used[kSlots];            // slot holds a magnitude (possibly with count 0)
  std::size_t distinct = 0;
  bool overflow = false;  // more than kMost distinct (or a NaN): not used
  void reset() noexcept;
  std::int32_t slot(Real m) noexcept;  // m's slot (added when new), or -1 on overflow
  std::size_t ascending(Count* out) const;  // the magnitudes with count > 0, ascending, into out[0, kMost)
  void count_into(TraceHistogram& histogram, int sign) const noexcept;  // ± every count into the histogram
};

}  // namespace horde
