#include "core/learners/magnitude_scan.h"

#include <cmath>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace horde {
namespace {

constexpr std::size_t kChunk = 16;  // entries per packed compare

// Bit j set when |x[j]| < edge, for j < kChunk.
std::uint32_t below_mask(const Real* x, Real edge) noexcept {
#if defined(__SSE2__) && !defined(HORDE_REAL_DOUBLE)
  const __m128 magnitude = _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff));
  const __m128 limit = _mm_set1_ps(edge);
  std::uint32_t mask = 0;
  for (std::size_t q = 0; q < kChunk; q += 4)
    mask |= static_cast<std::uint32_t>(_mm_movemask_ps(_mm_cmplt_ps(_mm_and_ps(_mm_loadu_ps(x + q), magnitude), limit)))
            << q;
  return mask;
#else
  std::uint32_t mask = 0;
  for (std::size_t j = 0; j < kChunk; ++j) mask |= static_cast<std::uint32_t>(std::abs(x[j]) < edge) << j;
  return mask;
#endif
}

// Entry k into below or between (or neither), as magnitude_positions defines them.
inline void classify(const Real* s, std::size_t k, Real low, Real high, std::uint32_t* below, std::uint32_t* between,
                     MagnitudeScan& found) noexcept {
  const Real m = std::abs(s[k]);
  if (m < low) {
    below[found.below++] = static_cast<std::uint32_t>(k);
  } else if (m < high) {
    between[found.between++] = static_cast<std::uint32_t>(k);
  }
}

}  // namespace

MagnitudeScan magnitude_positions_portable(const Real* s, std::size_t n, Real low, Real high, std::uint32_t* below,
                                           std::uint32_t* between) noexcept {
  // A chunk is looked at closer only when one of its entries is below high: few are.
  MagnitudeScan found;
  std::size_t k0 = 0;
  for (; k0 + kChunk <= n; k0 += kChunk) {
    for (std::uint32_t mask = below_mask(s + k0, high); mask != 0; mask &= mask - 1)
      classify(s, k0 + static_cast<std::size_t>(__builtin_ctz(mask)), low, high, below, between, found);
  }
  for (; k0 < n; ++k0) classify(s, k0, low, high, below, between, found);
  return found;
}

#if defined(__x86_64__) && !defined(HORDE_REAL_DOUBLE)
// 16 entries a step: two masked compares and two compressed stores, with no branch that
// depends on the data (the portable version branches per chunk and per hit, and the hits of
// an evicting trace fall at random). Compress into a register, then store: compressing
// straight to memory is far slower on AMD's Zen 4.
[[gnu::target("avx512f,popcnt")]] MagnitudeScan magnitude_positions_avx512(const float* s, std::size_t n, float low,
                                                                           float high, std::uint32_t* below,
                                                                           std::uint32_t* between) noexcept {
  const __m512 lower = _mm512_set1_ps(low), upper = _mm512_set1_ps(high);
  const __m512i sixteen = _mm512_set1_epi32(16);
  __m512i positions = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  MagnitudeScan found;
  std::size_t k = 0;
  for (; k + 16 <= n; k += 16) {
    const __m512 magnitude = _mm512_abs_ps(_mm512_loadu_ps(s + k));
    const __mmask16 under_upper = _mm512_cmp_ps_mask(magnitude, upper, _CMP_LT_OQ);  // false for NaN
    const __mmask16 under_lower = _mm512_mask_cmp_ps_mask(under_upper, magnitude, lower, _CMP_LT_OQ);
    const auto inside = static_cast<__mmask16>(under_upper & ~under_lower);
    _mm512_storeu_si512(below + found.below, _mm512_maskz_compress_epi32(under_lower, positions));
    _mm512_storeu_si512(between + found.between, _mm512_maskz_compress_epi32(inside, positions));
    found.below += static_cast<std::size_t>(__builtin_popcount(under_lower));
    found.between += static_cast<std::size_t>(__builtin_popcount(inside));
    positions = _mm512_add_epi32(positions, sixteen);
  }
  for (; k < n; ++k) classify(s, k, low, high, below, between, found);
  return found;
}
#endif

MagnitudeScan magnitude_positions(const Real* s, std::size_t n, Real low, Real high, std::uint32_t* below,
                                  std::uint32_t* between) noexcept {
#if defined(__x86_64__) && !defined(HORDE_REAL_DOUBLE)
  if (cpu_has_avx512()) return magnitude_positions_avx512(s, n, low, high, below, between);
#endif
  return magnitude_positions_portable(s, n, low, high, below, between);
}

}  // namespace horde
