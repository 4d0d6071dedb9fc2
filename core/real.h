// The numeric types every part of core/ agrees on.
#pragma once

#include <cstdint>

namespace horde {

// Weight and feature-value type. float32 by default (half the memory traffic of double);
// the double build (HORDE_REAL_DOUBLE) exists so that tests can check updates to 1e-12.
#ifdef HORDE_REAL_DOUBLE
using Real = double;
#else
using Real = float;
#endif

using Index = std::uint32_t;  // position of a feature in a weight vector

}  // namespace horde
