#include "core/cpu_features.h"

namespace horde {

bool cpu_has_avx512() noexcept {
#if defined(__x86_64__) && !defined(HORDE_REAL_DOUBLE)
  static const bool has = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("popcnt");
  return has;
#else
  return false;
#endif
}

}  // namespace horde
