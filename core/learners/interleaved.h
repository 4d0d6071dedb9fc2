// Sparse products over the interleaved state-action layout (weight i·A + a for state feature
// i under action a, as core/features/action_features.h): the A weights of a feature are
// contiguous, so each feature costs one short contiguous run instead of A scattered reads.
#pragma once

#include <cstddef>
#include <cstring>

#include "core/features/action_features.h"  // state_action_index: the layout rule
#include "core/real.h"
#include "core/sparse_vector.h"

namespace horde {

// Four Reals as one packed value (GCC/Clang vector extension; SSE on x86-64).
using Real4 = Real __attribute__((vector_size(4 * sizeof(Real))));

// out[b] = θᵀφ(s, b) for every action b with A known at compile time: each feature's row of
// A contiguous weights is A/4 packed multiply-adds (written explicitly: left alone, GCC
// vectorises across features instead, with scalar gathers).
template <Index A>
void action_values_fixed(const Real* theta, const SparseVector& phi, Real* out) noexcept {
  const Index* idx = phi.indices();
  const Real* val = phi.values();
  if constexpr (A % 4 == 0) {
    Real4 acc[A / 4] = {};
    for (std::size_t k = 0; k < phi.size(); ++k) {
      const Real* row = theta + static_cast<std::size_t>(idx[k]) * A;
      const Real x = val[k];
      const Real4 xs = {x, x, x, x};
      for (Index q = 0; q < A / 4; ++q) {
        Real4 r;
        std::memcpy(&r, row + 4 * q, sizeof r);
        acc[q] += xs * r;
      }
    }
    std::memcpy(out, acc, sizeof acc);
  } else {
    Real acc[A] = {};
    for (std::size_t k = 0; k < phi.size(); ++k) {
      const Real* row = theta + static_cast<std::size_t>(idx[k]) * A;
      const Real x = val[k];
      for (Index b = 0; b < A; ++b) acc[b] += x * row[b];
    }
    for (Index b = 0; b < A; ++b) out[b] = acc[b];
  }
}

// out[b] = θᵀφ(s, b) for every action b (out holds A entries). Common action counts use a
// fixed-size kernel; others a plain loop.
inline void action_values(const Real* theta, const SparseVector& phi, Index actions, Real* out) noexcept {
  switch (actions) {
    case 2: return action_values_fixed<2>(theta, phi, out);
    case 3: return action_values_fixed<3>(theta, phi, out);
    case 4: return action_values_fixed<4>(theta, phi, out);
    case 6: return action_values_fixed<6>(theta, phi, out);
    case 8: return action_values_fixed<8>(theta, phi, out);
    case 12: return action_values_fixed<12>(theta, phi, out);  // the paper's 12 roles
    case 16: return action_values_fixed<16>(theta, phi, out);
    default: break;
  }
  for (Index b = 0; b < actions; ++b) out[b] = 0;
  const Index* idx = phi.indices();
  const Real* val = phi.values();
  for (std::size_t k = 0; k < phi.size(); ++k) {
    const Real* row = theta + static_cast<std::size_t>(idx[k]) * actions;
    const Real x = val[k];
    for (Index b = 0; b < actions; ++b) out[b] += x * row[b];
  }
}

}  // namespace horde
