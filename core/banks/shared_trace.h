// The eligibility traces of a bank: one index set shared by K trace columns. Demons whose
// trace recursion is identical (same φ, γ, λ, ρ, I) share a column; demons whose recursions
// differ (other γ(s) or ρ) keep their own column but share the stored indices, so a pass over
// the trace reads each index once for all of them. Values are stored row-major
// (entry j, column k at j*K + k). With K = 1 the semantics are exactly SparseTrace's
// scale_and_add followed by its cap: decay, drop entries below the threshold, add, keep the
// `cap` largest. With K > 1 an entry is dropped only when every column is below the
// threshold, and the cap ranks entries by their largest magnitude over the columns.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/learners/trace_params.h"
#include "core/real.h"
#include "core/sparse_vector.h"

namespace horde {

class SharedTrace {
 public:
  // memory: size of the weight rows it indexes; columns: K >= 1; params validated.
  SharedTrace(std::size_t memory, std::size_t columns, const TraceParams& params);

  void clear() noexcept;  // all columns zero (episode start)
  // e_k = decay[k]·e_k, then e_k (+= | =) add[k]·φ for each column k; then threshold and cap.
  void decay_and_add(const Real* decay, const SparseVector& phi, const Real* add);

  std::size_t size() const noexcept { return index_.size(); }       // stored entries
  std::size_t columns() const noexcept { return columns_; }         // K
  const Index* indices() const noexcept { return index_.data(); }   // entry j's feature index
  const Real* values() const noexcept { return value_.data(); }     // entry j, column k at j*K + k
  Real value_at(Index i, std::size_t k) const noexcept;             // e_k,i (0 when not stored)
  std::uint64_t evictions() const noexcept { return evictions_; }   // entries dropped by the cap so far
  const TraceParams& params() const noexcept { return params_; }

 private:
  static constexpr std::int32_t kAbsent = -1;
  Real row_magnitude(std::size_t j) const noexcept;  // max_k |e_k| of entry j
  void remove_at(std::size_t j) noexcept;            // swap-remove entry j
  void enforce_cap();                                // keep the cap largest rows

  std::size_t columns_;
  TraceParams params_;
  std::vector<Index> index_;        // entry j -> feature index
  std::vector<Real> value_;         // row-major values, K per entry
  std::vector<std::int32_t> slot_;  // feature index -> entry j, or kAbsent
  std::vector<std::pair<Real, Index>> scratch_;  // reused by enforce_cap
  std::uint64_t evictions_ = 0;
};

}  // namespace horde
