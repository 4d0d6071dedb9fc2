// An eligibility trace stored sparsely, with a cap on stored entries (the paper: 2000).
// Entries live in two packed arrays plus a dense slot table (index -> position), so lookup,
// insertion and removal are O(1) and a pass over the trace touches only live entries.
// When the cap is exceeded the smallest magnitudes are dropped with one nth_element pass
// (O(entries)), and entries whose magnitude falls below the threshold are dropped on decay.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/real.h"
#include "core/sparse_vector.h"

namespace horde {

enum class TraceKind {
  accumulating,  // add(phi, c): e_i += c * phi_i
  replacing,     // add(phi, c): e_i  = c * phi_i for every active i (the old value is replaced)
};

class SparseTrace {
 public:
  // memory: size of the weight vector it indexes; cap: most stored entries (>= 1);
  // threshold: entries with |e_i| below it are dropped when the trace decays.
  SparseTrace(std::size_t memory, std::size_t cap = 2000, Real threshold = Real(1e-8),
              TraceKind kind = TraceKind::accumulating);

  void clear() noexcept;                          // e = 0 (episode start, or gamma*lambda*rho = 0)
  void scale(Real factor) noexcept;               // e *= factor; drops entries below threshold; 0 clears
  void add(const SparseVector& phi, Real c);      // accumulate or replace c*phi, then enforce the cap
  void add_entry(Index i, Real v);                // one entry (same rule as add), cap enforced at once
  void scale_and_add(Real factor, const SparseVector& phi, Real c);  // e = factor*e (+|=) c*phi

  Real dot(const Real* weights) const noexcept;                   // e^T weights
  void add_scaled_to(Real scale, Real* weights) const noexcept;   // weights += scale * e
  Real value_at(Index i) const noexcept;                          // e_i (0 when not stored)

  std::size_t size() const noexcept { return index_.size(); }     // stored entries
  std::size_t cap() const noexcept { return cap_; }
  std::size_t memory() const noexcept { return slot_.size(); }
  Real threshold() const noexcept { return threshold_; }
  TraceKind kind() const noexcept { return kind_; }
  const Index* indices() const noexcept { return index_.data(); } // stored entries, in no fixed order
  const Real* values() const noexcept { return value_.data(); }
  std::uint64_t evictions() const noexcept { return evictions_; } // entries dropped by the cap so far

 private:
  static constexpr std::int32_t kAbsent = -1;
  void insert_or_update(Index i, Real v);   // applies the kind's rule to one entry
  void remove_at(std::size_t position);     // swap-remove, keeping slot_ consistent
  void enforce_cap();                       // keep the cap_ largest |e_i|

  std::vector<Index> index_;        // live indices (packed)
  std::vector<Real> value_;         // live values, aligned with index_
  std::vector<std::int32_t> slot_;  // memory-sized: position of index i in index_, or kAbsent
  std::vector<std::pair<Real, Index>> scratch_;  // reused by enforce_cap; no allocation per step
  std::size_t cap_;
  Real threshold_;
  TraceKind kind_;
  std::uint64_t evictions_ = 0;
};

}  // namespace horde
