// The tag of the Real this build of core uses (see the link check in real.h).
#include "core/real.h"

namespace horde::link_check {
#ifdef HORDE_REAL_DOUBLE
extern const int core_built_with_double_real = 1;
#else
extern const int core_built_with_float_real = 1;
#endif
}  // namespace horde::link_check
