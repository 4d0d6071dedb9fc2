// The scan behind a capped trace's evictions: which of the packed stored values lie below a
// magnitude, and which lie in a band above it. It runs over every stored entry (2000 for the
// paper's cap) whenever the cap evicts, so it has a vector version for each CPU: AVX-512
// where the CPU has it (chosen at run time; the build stays generic x86-64), SSE2 otherwise.
// All versions give the same positions in the same order.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/cpu_features.h"
#include "core/real.h"

namespace horde {

struct MagnitudeScan {  // how many positions magnitude_positions found
  std::size_t below = 0;    // positions written to `below`
  std::size_t between = 0;  // positions written to `between`
};

// The positions k < n with |s[k]| < low into below, and those with low <= |s[k]| < high into
// between, each ascending. NaN is in neither. Each output needs room for n + 16 positions
// (vector stores write whole chunks). Uses the fastest version this CPU runs.
MagnitudeScan magnitude_positions(const Real* s, std::size_t n, Real low, Real high, std::uint32_t* below,
                                  std::uint32_t* between) noexcept;

// The versions themselves, for tests that compare them.
MagnitudeScan magnitude_positions_portable(const Real* s, std::size_t n, Real low, Real high, std::uint32_t* below,
                                           std::uint32_t* between) noexcept;  // SSE2 where it exists, else scalar
#if defined(__x86_64__) && !defined(HORDE_REAL_DOUBLE)
MagnitudeScan magnitude_positions_avx512(const float* s, std::size_t n, float low, float high, std::uint32_t* below,
                                         std::uint32_t* between) noexcept;  // only where cpu_has_avx512()
#endif

}  // namespace horde
