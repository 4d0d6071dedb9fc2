// The inner loops of a demon bank: each runs over the demons [0, n) of one weight row (or of
// one column's slice of it), contiguous floats. They are separate functions with restrict-
// qualified pointers so that the compiler vectorises them: written inline in the bank, the
// many pointers into one object defeat its alias analysis and the hottest loop stays scalar.
// A caller never passes overlapping arrays.
#pragma once

#include <cstddef>

#include "core/real.h"

namespace horde::row {

// out[d] += x·row[d].
inline void add_scaled_row(Real* __restrict out, const Real* __restrict row, Real x, std::size_t n) noexcept {
  for (std::size_t d = 0; d < n; ++d) out[d] += x * row[d];
}

// row[d] += c[d]·x (a per-demon coefficient times one feature value).
inline void add_coefficients(Real* __restrict row, const Real* __restrict c, Real x, std::size_t n) noexcept {
  for (std::size_t d = 0; d < n; ++d) row[d] += c[d] * x;
}

// out[d] += x·(row[d] + e·pending[d]): a lazy row's true weights, read.
inline void add_true_row(Real* __restrict out, const Real* __restrict row, Real x, Real e,
                         const Real* __restrict pending, std::size_t n) noexcept {
  for (std::size_t d = 0; d < n; ++d) out[d] += x * (row[d] + e * pending[d]);
}

// row[d] += e·pending[d]: a lazy row's pending update applied.
inline void sync(Real* __restrict row, Real e, const Real* __restrict pending, std::size_t n) noexcept {
  for (std::size_t d = 0; d < n; ++d) row[d] += e * pending[d];
}

// A lazy GTD row synced (v and w by before·pending) while A_d = Σ ẽ w follows the change of
// its stored value: corr[d] += change·w_new.
inline void sync_pair(Real* __restrict v, Real* __restrict w, Real* __restrict corr, Real before, Real change,
                      const Real* __restrict pv, const Real* __restrict pw, std::size_t n) noexcept {
  for (std::size_t d = 0; d < n; ++d) {
    const Real w_new = w[d] + before * pw[d];
    w[d] = w_new;
    corr[d] += change * w_new;
    v[d] += before * pv[d];
  }
}

// The eager GTD trace pass for one stored value s: ew[d] += s·w[d] (old w), v[d] += av[d]·s,
// w[d] += aw[d]·s (as the reference learners' fused pass).
inline void trace_pair(Real* __restrict v, Real* __restrict w, Real* __restrict ew, const Real* __restrict av,
                       const Real* __restrict aw, Real s, std::size_t n) noexcept {
  for (std::size_t d = 0; d < n; ++d) {
    const Real wi = w[d];
    ew[d] += s * wi;
    v[d] += av[d] * s;
    w[d] = wi + aw[d] * s;
  }
}

// w[d] += c[d]·x, and A_d = Σ ẽ ŵ follows: corr[d] += e·c[d]·x.
inline void add_coefficients_tracked(Real* __restrict w, Real* __restrict corr, const Real* __restrict c, Real x, Real e,
                                     std::size_t n) noexcept {
  for (std::size_t d = 0; d < n; ++d) {
    const Real change = c[d] * x;
    w[d] += change;
    corr[d] += e * change;
  }
}

// acc[d] += x[d].
inline void add_vector(Real* __restrict acc, const Real* __restrict x, std::size_t n) noexcept {
  for (std::size_t d = 0; d < n; ++d) acc[d] += x[d];
}

// a[d] /= f.
inline void divide(Real* __restrict a, Real f, std::size_t n) noexcept {
  for (std::size_t d = 0; d < n; ++d) a[d] /= f;
}

// Asks for the first `n` floats of a row (at most 16 cache lines) ahead of their use: rows are
// visited in random order, so the hardware prefetcher cannot see the next one coming.
inline void prefetch(const Real* row, std::size_t n) noexcept {
  constexpr std::size_t kLine = 64 / sizeof(Real), kLines = 16;
  const std::size_t lines = n / kLine + 1 < kLines ? n / kLine + 1 : kLines;
  for (std::size_t l = 0; l < lines; ++l) __builtin_prefetch(row + l * kLine, 1);
}

}  // namespace horde::row
