// How a learner's eligibility trace is stored: cap on entries, drop threshold, kind.
#pragma once

#include <cstddef>
#include <string_view>

#include "core/real.h"
#include "core/sparse_trace.h"  // TraceKind

namespace horde {

struct TraceParams {
  std::size_t cap = 2000;                    // most stored entries (paper: 2000); >= 1
  Real threshold = Real(1e-8);               // entries with |e_i| below it are dropped; >= 0
  TraceKind kind = TraceKind::accumulating;  // accumulating (e_i += c·φ_i) or replacing (e_i = c·φ_i)
};

// Throws InvalidParameter naming `where` unless cap >= 1 and threshold is finite and >= 0.
void validate(std::string_view where, const TraceParams& params);

}  // namespace horde
