#include "core/learners/changed_positions.h"

#include <cstring>

#if defined(__x86_64__) && !defined(HORDE_REAL_DOUBLE)
#include <immintrin.h>
#endif

namespace horde {
namespace {

bool bits_differ(Real a, Real b) noexcept { return std::memcmp(&a, &b, sizeof(Real)) != 0; }

}  // namespace

std::size_t changed_positions_portable(const Index* a, const Real* x, const Index* b, const Real* y, std::size_t n,
                                       std::uint32_t* out) noexcept {
  std::size_t count = 0;
  for (std::size_t k = 0; k < n; ++k) {  // every position written, kept when it differs
    out[count] = static_cast<std::uint32_t>(k);
    count += (a[k] != b[k]) | bits_differ(x[k], y[k]);
  }
  return count;
}

#if defined(__x86_64__) && !defined(HORDE_REAL_DOUBLE)
// 16 positions a step: two integer compares (the values' bits compared as integers) and one
// compressed store, into a register first (compressing straight to memory is far slower on
// AMD's Zen 4).
[[gnu::target("avx512f,popcnt")]] std::size_t changed_positions_avx512(const Index* a, const float* x, const Index* b,
                                                                       const float* y, std::size_t n,
                                                                       std::uint32_t* out) noexcept {
  const __m512i sixteen = _mm512_set1_epi32(16);
  __m512i positions = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  std::size_t count = 0, k = 0;
  for (; k + 16 <= n; k += 16) {
    const __mmask16 index_differs = _mm512_cmpneq_epi32_mask(_mm512_loadu_si512(a + k), _mm512_loadu_si512(b + k));
    const __mmask16 value_differs = _mm512_cmpneq_epi32_mask(_mm512_loadu_si512(x + k), _mm512_loadu_si512(y + k));
    const auto differs = static_cast<__mmask16>(index_differs | value_differs);
    _mm512_storeu_si512(out + count, _mm512_maskz_compress_epi32(differs, positions));
    count += static_cast<std::size_t>(__builtin_popcount(differs));
    positions = _mm512_add_epi32(positions, sixteen);
  }
  for (; k < n; ++k) {
    out[count] = static_cast<std::uint32_t>(k);
    count += (a[k] != b[k]) | bits_differ(x[k], y[k]);
  }
  return count;
}
#endif

std::size_t changed_positions(const Index* a, const Real* x, const Index* b, const Real* y, std::size_t n,
                              std::uint32_t* out) noexcept {
#if defined(__x86_64__) && !defined(HORDE_REAL_DOUBLE)
  if (cpu_has_avx512()) return changed_positions_avx512(a, x, b, y, n, out);
#endif
  return changed_positions_portable(a, x, b, y, n, out);
}

}  // namespace horde
