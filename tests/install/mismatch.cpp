// Compiled with HORDE_REAL_DOUBLE against the float Horde::core: core/real.h's link check
// must make this fail to link (undefined horde::link_check::core_built_with_double_real).
#include "core/real.h"

int main() { return sizeof(horde::Real) == 8 ? 0 : 1; }
