// Where one feature vector differs from another, position by position: what GTD(λ)'s held
// path (held_features.h) visits each step. About one position in five differs, at random, so
// the versions here have no branch on the data: AVX-512 compressed stores where the CPU has
// them (chosen at run time; the build stays generic x86-64), a branch-free scalar loop
// otherwise. Both give the same positions in the same order.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/cpu_features.h"
#include "core/real.h"

namespace horde {

// The positions k < n where index a[k] differs from b[k] or value x[k] from y[k] in some bit
// (so −0 differs from 0, and a NaN from itself only if its bits differ), ascending, into out,
// which needs room for n + 16 positions (vector stores write whole chunks). Returns how many.
std::size_t changed_positions(const Index* a, const Real* x, const Index* b, const Real* y, std::size_t n,
                              std::uint32_t* out) noexcept;

// The versions themselves, for tests that compare them.
std::size_t changed_positions_portable(const Index* a, const Real* x, const Index* b, const Real* y, std::size_t n,
                                       std::uint32_t* out) noexcept;
#if defined(__x86_64__) && !defined(HORDE_REAL_DOUBLE)
std::size_t changed_positions_avx512(const Index* a, const float* x, const Index* b, const float* y, std::size_t n,
                                     std::uint32_t* out) noexcept;  // only where cpu_has_avx512()
#endif

}  // namespace horde
