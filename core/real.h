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

// A float/double mismatch must not link: every file that includes this header refers to the
// tag of its own Real, and core/real.cpp defines only the tag of the Real core was built
// with. Code compiled with HORDE_REAL_DOUBLE against the float core (or the other way round)
// fails with "undefined reference to horde::link_check::core_built_with_..._real".
namespace link_check {
#ifdef HORDE_REAL_DOUBLE
extern const int core_built_with_double_real;  // defined by the double build of core only
[[gnu::used]] static const int* const real_tag = &core_built_with_double_real;  // the reference that checks
#else
extern const int core_built_with_float_real;  // defined by the float build of core only
[[gnu::used]] static const int* const real_tag = &core_built_with_float_real;  // the reference that checks
#endif
}  // namespace link_check

}  // namespace horde
