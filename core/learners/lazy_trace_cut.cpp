// LazyTrace's cut (lazy_trace_cut.h explains it): the threshold's dead entries, the cap's
// victims, and the ordering of the cut bin alone.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/learners/lazy_trace.h"
#include "core/learners/magnitude_scan.h"

namespace horde {
namespace {

constexpr std::size_t kRefineAbove = 256; // a cut bin with more candidates gets a second histogram

}  // namespace

void LazyTrace::select_dead() {
  // Fresh (staged) entries are never dead in their first step, as in SparseTrace.
  doomed_.clear();
  if (params_.threshold == 0 || index_.empty()) return;
  if (histogram_.count_up_to(bin_of(dead_below_)) == 0) return;  // nothing small enough to be dead
  const std::size_t n = index_.size();
  for (std::size_t k = 0; k < n; ++k)
    if (std::abs(stored_[k]) < dead_below_ && touched_[k] != step_) doomed_.push_back(static_cast<std::uint32_t>(k));
}

void LazyTrace::select_evictions() {
  // Sizes and data pointers in locals: the loops' stores (slots, bins) would otherwise make
  // the compiler reload them from the vectors at every iteration.
  const std::size_t staged = staged_count_;
  const Index* staged_index = staged_index_.data();
  const Real* staged_value = staged_value_.data();
  std::int32_t* slot = slot_.data();
  const std::size_t excess = index_.size() + staged - params_.cap;
  // The staged entries join the histogram (a run of equal bins is counted once); then every
  // entry in a bin below the cut bin goes and the cut bin alone is ordered.
  staged_bin_.resize(staged);
  std::int32_t* staged_bin = staged_bin_.data();
  int run_bin = -1, run = 0;
  for (std::size_t k = 0; k < staged; ++k) {
    const int b = bin_of(staged_value[k]);
    staged_bin[k] = b;
    if (b != run_bin) {
      if (run) count(run_bin, run);
      run_bin = b;
      run = 0;
    }
    ++run;
  }
  if (run) count(run_bin, run);
  const int cut = histogram_.lowest_bin_reaching(excess);
  const std::size_t at_or_below = histogram_.count_up_to(cut);
  std::size_t from_cut = excess - (cut > 0 ? histogram_.count_up_to(cut - 1) : 0);  // >= 1
  candidates_.clear();
  std::size_t staged_at_or_below = 0;
  run_bin = -1;
  run = 0;
  for (std::size_t k = 0; k < staged; ++k) {
    const int b = staged_bin[k];
    if (b > cut) continue;
    ++staged_at_or_below;
    if (b < cut) {  // dropped before it was ever stored (histogram runs counted at once)
      slot[staged_index[k]] = kAbsent;
      staged_bin[k] = -1;
      if (b != run_bin) {
        if (run) count(run_bin, -run);
        run_bin = b;
        run = 0;
      }
      ++run;
    } else {
      candidates_.push_back({std::abs(staged_value[k]), staged_index[k], -1 - static_cast<std::int32_t>(k)});
    }
  }
  if (run) count(run_bin, -run);
  doomed_.clear();
  if (at_or_below > staged_at_or_below) scan_stored(cut);  // some stored entries are at or below the cut bin
  const bool clamped = cut == 0 || cut == TraceHistogram::kBins - 1;  // (double) bins that lump exponents together
  // candidates_[0, sure) are losers without ordering; the rest is ordered.
  std::size_t sure = 0;
  if (candidates_.size() > kRefineAbove) {
    sure = split_by_magnitude(from_cut);
    if (sure == kTooManyMagnitudes) sure = clamped ? 0 : refine_candidates(from_cut);
  }
  // Drop order: smaller magnitude first; on equal magnitudes the higher index goes first
  // (SparseTrace keeps the lower index), so the kept set is deterministic.
  auto drops_first = [](const Candidate& a, const Candidate& b) {
    return a.magnitude < b.magnitude || (a.magnitude == b.magnitude && a.index > b.index);
  };
  if (from_cut < candidates_.size() && from_cut > sure)
    std::nth_element(candidates_.begin() + static_cast<std::ptrdiff_t>(sure),
                     candidates_.begin() + static_cast<std::ptrdiff_t>(from_cut - 1), candidates_.end(), drops_first);
  const std::size_t scanned = doomed_.size();
  int staged_losers = 0;  // all in the cut bin: counted out of the histogram at once
  const Candidate* candidates = candidates_.data();
  for (std::size_t c = 0; c < from_cut; ++c) {
    const Candidate& loser = candidates[c];
    if (loser.where >= 0) {
      doomed_.push_back(static_cast<std::uint32_t>(loser.where));
    } else {
      const std::size_t k = static_cast<std::size_t>(-1 - loser.where);
      slot[staged_index[k]] = kAbsent;
      staged_bin[k] = -1;
      ++staged_losers;
    }
  }
  if (staged_losers) count(cut, -staged_losers);
  if (doomed_.size() > scanned && scanned > 0) {  // two ascending runs: merge them
    std::sort(doomed_.begin() + static_cast<std::ptrdiff_t>(scanned), doomed_.end());
    merged_.resize(doomed_.size());
    std::merge(doomed_.begin(), doomed_.begin() + static_cast<std::ptrdiff_t>(scanned),
               doomed_.begin() + static_cast<std::ptrdiff_t>(scanned), doomed_.end(), merged_.begin());
    doomed_.swap(merged_);
  } else if (scanned == 0) {
    std::sort(doomed_.begin(), doomed_.end());
  }
  evictions_ += excess;
}

void LazyTrace::scan_stored(int cut) {
  // Stored entries in bins below `cut` are doomed, those in `cut` are candidates. Packed
  // compares of |stored| with the lower edges of bins cut and cut + 1 find them (exact: bins
  // are monotone in |stored|), and only those few are looked at.
  const std::size_t n = index_.size();
  const Real* s = stored_.data();
#ifdef HORDE_REAL_DOUBLE
  const bool exact = cut + 1 < TraceHistogram::kBins;  // the edge test is exact for every bin
#else
  const bool exact = cut + 1 <= (0x7f800000 >> 19);  // up to the infinity bin
#endif
  auto candidate = [&](std::size_t k) {
    candidates_.push_back({std::abs(s[k]), index_[k], static_cast<std::int32_t>(k)});
  };
  if (!exact) {  // the top bin (where NaN shares bins with ∞): by bin_of itself
    for (std::size_t k = 0; k < n; ++k) {
      const int b = bin_of(s[k]);
      if (b < cut) {
        doomed_.push_back(static_cast<std::uint32_t>(k));
      } else if (b == cut) {
        candidate(k);
      }
    }
    return;
  }
  if (scan_positions_.size() < 2 * n + 32) scan_positions_.resize(2 * n + 32);  // rare: a larger trace than before
  std::uint32_t* below = scan_positions_.data();
  std::uint32_t* between = below + n + 16;
  const MagnitudeScan found =
      magnitude_positions(s, n, cut > 0 ? TraceHistogram::lower_edge(cut) : Real(0), TraceHistogram::lower_edge(cut + 1), below, between);
  doomed_.insert(doomed_.end(), below, below + found.below);
  for (std::size_t c = 0; c < found.between; ++c) candidate(between[c]);
}


std::size_t LazyTrace::refine_candidates(std::size_t from_cut) {
  // All candidates share the cut bin; the following bits of |stored|, a digit at a time,
  // order them further (a radix select). At each level those below the digit's cut are sure
  // losers, those above it stay, and only the entries at the cut go on:
  // candidates_ = [sure losers | still to be ordered]. Equal magnitudes end up together and
  // are ordered by index by the caller.
  std::size_t sure = 0;
  for (int level = 0; level < TraceHistogram::kLevels && candidates_.size() - sure > kRefineAbove; ++level) {
    std::fill(sub_bins_.begin(), sub_bins_.end(), 0u);
    for (std::size_t c = sure; c < candidates_.size(); ++c)
      ++sub_bins_[static_cast<std::size_t>(TraceHistogram::digit_of(candidates_[c].magnitude, level))];
    const std::size_t need = from_cut - sure;  // >= 1 losers still to find
    std::size_t below = 0;
    int cut = 0;
    while (below + sub_bins_[static_cast<std::size_t>(cut)] < need) below += sub_bins_[static_cast<std::size_t>(cut++)];
    if (sub_bins_[static_cast<std::size_t>(cut)] == candidates_.size() - sure) continue;  // one digit for all: next level
    const auto first = candidates_.begin() + static_cast<std::ptrdiff_t>(sure);
    auto end_below = std::partition(first, candidates_.end(),
                                    [&](const Candidate& c) { return TraceHistogram::digit_of(c.magnitude, level) < cut; });
    auto end_at = std::partition(end_below, candidates_.end(),
                                 [&](const Candidate& c) { return TraceHistogram::digit_of(c.magnitude, level) == cut; });
    candidates_.erase(end_at, candidates_.end());
    sure += below;
  }
  return sure;
}

std::size_t LazyTrace::split_by_magnitude(std::size_t from_cut) {
  // Counts per distinct magnitude, then the cut magnitude m* from the counts in ascending
  // order: candidates below m* are sure losers, those above it stay (erased from candidates_),
  // the ties at m* are left for the caller to order by index: candidates_ = [sure losers | ties at m*].
  MagnitudeCounts& table = cut_magnitudes_;
  table.reset();
  for (const Candidate& c : candidates_) {
    const std::int32_t h = table.slot(c.magnitude);
    if (h < 0) return kTooManyMagnitudes;  // too many, or a NaN (no order by value)
    ++table.count[h];
  }
  MagnitudeCounts::Count sorted[MagnitudeCounts::kMost];
  table.ascending(sorted);
  std::size_t below = 0, t = 0;
  while (below + sorted[t].count < from_cut) below += sorted[t++].count;  // from_cut <= candidates: t < d
  const Real cut = sorted[t].magnitude;
  const auto end_below = std::partition(candidates_.begin(), candidates_.end(),
                                        [cut](const Candidate& c) { return c.magnitude < cut; });
  const auto end_at = std::partition(end_below, candidates_.end(), [cut](const Candidate& c) { return c.magnitude == cut; });
  candidates_.erase(end_at, candidates_.end());
  return below;
}

void LazyTrace::stage_gradient_rows_in_full(const SparseVector& rows, Index actions, Real c, const Real* g) {
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Real x = c * rows.value(k);
    const Index first = rows.index(k) * actions;
    for (Index b = 0; b < actions; ++b) {
      std::int32_t& slot = slot_[first + b];
      if (slot >= 0) continue;  // added in the first pass
      if (slot == kCounted) slot = kAbsent;
      const Real v = x * g[b];
      if (slot == kAbsent) {
        if (v == 0) continue;  // accumulating: an absent entry plus 0 stays absent
        stage(first + b, slot, v * inverse_scale_);
      } else {
        add_unstored(first + b, slot, v, v * inverse_scale_);  // staged by an earlier row: accumulates
      }
    }
  }
}


Real LazyTrace::sure_loser_magnitude(int cut, std::size_t above) const {
  // Fresh magnitudes m of the cut bin, largest first: all fresh entries of magnitude m are sure
  // losers once `above` (entries in higher bins) plus the fresh entries larger than m reach the
  // cap; then so are all smaller ones. Stored entries of the cut bin are not counted (safe).
  MagnitudeCounts::Count sorted[MagnitudeCounts::kMost];
  std::size_t larger = above;
  for (std::size_t k = fresh_magnitudes_.ascending(sorted); k-- > 0;) {
    if (bin_of(sorted[k].magnitude) != cut) continue;
    if (larger >= params_.cap) return sorted[k].magnitude;
    larger += sorted[k].count;
  }
  return -1;
}


}  // namespace horde
