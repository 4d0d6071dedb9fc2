// What the CPU running this process can do, for the few kernels that have a version for a
// newer instruction set than the build's (generic x86-64). Each such kernel is compiled for
// its instruction set alone (a target attribute) and called only when this says so; every
// version gives the same results.
#pragma once

namespace horde {

// AVX-512F and POPCNT (checked once, by CPUID). False off x86-64 and in the double build,
// which keeps to its portable code.
bool cpu_has_avx512() noexcept;

}  // namespace horde
