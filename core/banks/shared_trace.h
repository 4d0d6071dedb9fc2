// The eligibility traces of a bank: K trace columns over one shared index set. Demons whose
// trace recursion is identical (same φ, γ, λ, ρ, I) share a column; demons whose recursions
// differ (other γ(s) or ρ) keep their own column but share the stored indices, so a pass over
// the trace reads each index once for all of them.
//
// Each column behaves exactly as its own LazyTrace (core/learners/lazy_trace.h) would: values
// are kept as e_k = scale_k · stored (renormalised when the scale leaves [2^-20, 2^20]), with
// the same decay, threshold and cap rules and the same tie breaking, so each column's live
// entries are those of a per-demon reference trace fed the same stream and its values agree
// to rounding. The cap and the threshold act per column (column k keeps its own `cap`
// largest magnitudes); an index stays in the shared set while any column holds it. A
// column's entry is live iff its stored value is non-zero: an entry the reference would hold
// at exactly 0 (a replacing add of 0) changes no weight, and zeros are the first the
// reference's cap drops, so leaving them out changes nothing.
//
// Change reports: every step lists each entry whose values changed (with its values before
// and after, and the step at which it was last reported), plus every entry not reported for
// `report_age` steps. A lazy bank syncs exactly these rows of its weights (prediction_bank.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/learners/trace_params.h"
#include "core/real.h"
#include "core/sparse_vector.h"

namespace horde {

class StateReader;  // core/horde/state_archive.h
class StateWriter;

// The entries one decay_and_add changed or refreshed, with their values before and after,
// and which of them carry the step's φ (so that a bank reads φ's rows while syncing them).
struct TraceChanges {
  std::vector<Index> index;            // feature index of each report
  std::vector<std::uint64_t> since;    // step at which that entry was last reported (its sync step)
  std::vector<Real> before, after;     // K stored values per report, before and after this step
  std::vector<Real> phi;               // per report: the sum of φ's values at its index (0: not in φ)
  std::vector<std::uint8_t> covered;   // per entry of φ: 1 if its index was reported (its value is in phi)
  std::size_t size() const noexcept { return index.size(); }  // reports this step
};

class SharedTrace {
 public:
  // memory: size of the weight rows it indexes (< 2^31); columns: K >= 1; params validated;
  // report_age: report every entry at least once per this many steps (0: only on change).
  SharedTrace(std::size_t memory, std::size_t columns, const TraceParams& params, std::uint64_t report_age = 0);

  void clear() noexcept;  // all columns zero, scales 1 (episode start); reports nothing
  // One step of every column k: e_k = decay[k]·e_k (0 clears), entries below the threshold
  // dropped, then e_k (+= | =) add[k]·φ, then column k cut back to its `cap` largest.
  void decay_and_add(const Real* decay, const SparseVector& phi, const Real* add);

  std::uint64_t step() const noexcept { return step_; }              // decay_and_add calls so far
  std::size_t size() const noexcept { return index_.size(); }        // stored entries (union of columns)
  std::size_t columns() const noexcept { return columns_; }          // K
  const Index* indices() const noexcept { return index_.data(); }    // entry j's feature index
  const Real* stored() const noexcept { return stored_.data(); }     // entry j, column k at j*K + k
  const std::uint64_t* reported() const noexcept { return reported_.data(); }  // step entry j was last reported
  Real scale(std::size_t k) const noexcept { return column_[k].scale; }  // e_k = scale(k) · stored
  // Factor by which column k's stored values were multiplied in the last step (1 if none).
  Real renormalised(std::size_t k) const noexcept { return column_[k].renormalised; }
  // Column k's scale restarted at 1 in the last step (it was cleared or empty).
  bool restarted(std::size_t k) const noexcept { return column_[k].restarted; }
  std::int32_t position(Index i) const noexcept { return slot_[i]; }  // entry of feature i, or -1
  Real value_at(Index i, std::size_t k) const noexcept;               // e_k,i (0 when not stored)
  std::size_t column_size(std::size_t k) const noexcept { return column_[k].live; }  // live entries of column k
  std::uint64_t evictions() const noexcept { return evictions_; }     // entries dropped by the caps so far
  const TraceParams& params() const noexcept { return params_; }
  const TraceChanges& changes() const noexcept { return changes_; }   // reports of the last step
  void save(StateWriter& out) const;  // every column's entries, scales and step (checkpoints; bank_state.cpp)
  void load(StateReader& in);         // restores what save() wrote, into a trace of the same shape

 private:
  struct Column {
    Real scale = 1, inverse = 1;  // e = scale·stored; inverse = 1/scale (as LazyTrace)
    Real dead_below = 0;          // untouched stored values below it are dropped
    Real renormalised = 1;        // see renormalised()
    bool restarted = false;       // see restarted()
    std::size_t live = 0;         // non-zero stored values
  };

  void decay(const Real* factor);                 // LazyTrace::decay for every column (0 clears)
  void report(std::size_t j);                     // records entry j's values before its first change this step
  void set(std::size_t j, std::size_t k, Real value) noexcept;  // stored value, keeping the live counts
  void drop_below_threshold();                    // untouched entries (before this step's add) below it
  void add(const SparseVector& phi, const Real* add);
  void enforce_cap(std::size_t k);                // column k keeps its cap largest magnitudes
  void report_old_entries();                      // entries not reported for report_age steps
  void finish_reports(const SparseVector& phi);   // after-values and φ weights, then drop entries no column holds
  void remove_at(std::size_t j) noexcept;         // swap-remove entry j
  template <class Self, class Archive>
  static void fields(Self& self, Archive& archive);  // the members save() and load() move

  std::size_t columns_;
  TraceParams params_;
  std::uint64_t report_age_;
  std::vector<Column> column_;
  std::vector<Index> index_;              // entry j -> feature index
  std::vector<Real> stored_;              // K per entry
  std::vector<std::uint64_t> reported_;   // entry j -> step of its last report
  std::vector<std::uint32_t> report_;     // entry j -> its report this step (valid when reported_[j] == step_)
  std::vector<std::int32_t> slot_;        // feature index -> entry j, or -1
  std::vector<std::pair<Real, Index>> scratch_;  // reused by enforce_cap
  TraceChanges changes_;
  std::uint64_t step_ = 0;
  std::uint64_t evictions_ = 0;
};

}  // namespace horde
