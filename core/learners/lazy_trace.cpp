#include "core/learners/lazy_trace.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>

#include "core/check.h"
#include "core/learners/magnitude_scan.h"

namespace horde {
namespace {

constexpr std::size_t kRefineAbove = 256; // a cut bin with more candidates gets a second histogram
constexpr int kBinsPerOctave = 16;        // a bin is 4 bits of mantissa under the exponent

}  // namespace

LazyTrace::LazyTrace(std::size_t memory, const TraceParams& params) : params_(params) {
  validate("LazyTrace", params);
  require_at_least_one("LazyTrace", "memory", static_cast<long long>(memory));
  if (memory > static_cast<std::size_t>(INT32_MAX) / 2)
    throw InvalidParameter("LazyTrace: memory = " + std::to_string(memory) + ": expected below 2^30");
  slot_.assign(memory, kAbsent);
  // Room for a full trace plus a large step of new entries; beyond it vectors grow (rarely).
  const std::size_t room = std::min(memory, params.cap + 8192);
  index_.reserve(room);
  stored_.reserve(room);
  mark_.reserve(room);
  touched_.reserve(room);
  grow_staging(room);  // sized once; staged_count_ says how many are in use
  staged_bin_.reserve(room);
  candidates_.reserve(room);
  doomed_.reserve(room);
  merged_.reserve(room);
  scan_positions_.resize(2 * room + 32);  // scan_stored's two lists with their vector slack
  bins_.assign(kBins, 0);
  groups_.assign(kGroups, 0);
  sub_bins_.assign(kSubBins, 0);
  dead_below_ = params_.threshold;
}

void LazyTrace::clear_storage() noexcept {
  if (!index_.empty()) {
    std::fill(bins_.begin(), bins_.end(), 0u);
    std::fill(groups_.begin(), groups_.end(), 0u);
  }
  for (Index i : index_) slot_[i] = kAbsent;
  for (std::size_t k = 0; k < staged_count_; ++k) slot_[staged_index_[k]] = kAbsent;
  index_.clear();
  stored_.clear();
  mark_.clear();
  touched_.clear();
  staged_count_ = 0;
  restart_scale_and_sum();
}

void LazyTrace::restart_scale_and_sum() noexcept {
  scale_ = inverse_scale_ = 1;
  dead_below_ = params_.threshold;
  accumulated_ = 0;
  set_uniform_marks(0);
  steps_since_reset_ = 0;
}

void LazyTrace::renormalise_storage() noexcept {
  std::fill(bins_.begin(), bins_.end(), 0u);
  std::fill(groups_.begin(), groups_.end(), 0u);
  for (std::size_t k = 0; k < stored_.size(); ++k) {
    stored_[k] *= scale_;
    count(bin_of(stored_[k]), +1);
  }
  scale_ = 1;
}

bool LazyTrace::shift_bins(Real scale, int& low, int& high, int& p) const noexcept {
  if (!(scale > 0) || !std::isfinite(scale)) return false;
  p = std::ilogb(scale);  // scale = m·2^p, 1 <= m < 2
  // Times 2^p, a value moves by p·16 bins, as long as it stays in the bins of normal finite
  // values [16, 4080) (doubles: those of float range); zero, subnormals, NaN and the clamped
  // ends do not, so they must not be present.
  constexpr int kFirstNormal = 16, kFirstNonFinite = 255 * 16;
  low = lowest_bin_reaching(1);
  high = lowest_bin_reaching(index_.size());  // lowest, highest in use
  const int by = p * kBinsPerOctave;
  return !(p < -126 || p > 127 || std::min(low, low + by) < kFirstNormal || std::max(high, high + by) >= kFirstNonFinite);
}

Real LazyTrace::shift_storage() noexcept {
  int low, high, p;
  if (!shift_bins(scale_, low, high, p)) return 0;
  const int by = p * kBinsPerOctave;
  // stored *= 2^p and scale *= 2^-p keep every e_i = scale·stored; (S − mark) *= 2^-p keeps
  // every pending stored·(S − mark). All exact: powers of two, results in the normal range.
  const Real up = std::ldexp(Real(1), p);
  for (Real& v : stored_) v *= up;
  scale_ = std::ldexp(scale_, -p);
  const double down = std::ldexp(1.0, -p);
  const double sum = accumulated_;
  if (nothing_pending_) {
    std::fill(mark_.begin(), mark_.end(), 0.0);
  } else {
    for (double& m : mark_) m = (m - sum) * down;
  }
  if (uniform_marks_) uniform_mark_ = (uniform_mark_ - sum) * down;
  accumulated_ = 0;
  steps_since_reset_ = 0;
  shift_histogram(low, high, by);
  return up;
}

void LazyTrace::shift_histogram(int low, int high, int by) noexcept {
  std::uint32_t* bins = bins_.data();
  std::memmove(bins + low + by, bins + low, static_cast<std::size_t>(high - low + 1) * sizeof(std::uint32_t));
  if (by > 0) std::fill(bins + low, bins + std::min(low + by, high + 1), 0u);  // what the move left behind
  if (by < 0) std::fill(bins + std::max(high + by + 1, low), bins + high + 1, 0u);
  for (int g = 0; g < kGroups; ++g) {
    std::uint32_t total = 0;
    for (int b = g << kGroupBits; b < (g + 1) << kGroupBits; ++b) total += bins[b];
    groups_[static_cast<std::size_t>(g)] = total;
  }
}

void LazyTrace::grow_staging(std::size_t room) {
  const std::size_t size = std::max(room, 2 * staged_index_.size());
  staged_index_.resize(size);
  staged_value_.resize(size);
}

void LazyTrace::insert_staged(std::size_t k) {
  const Index i = staged_index_[k];
  slot_[i] = static_cast<std::int32_t>(index_.size());
  index_.push_back(i);
  stored_.push_back(staged_value_[k]);
  mark_.push_back(accumulated_);  // settle() notes the mark
  touched_.push_back(step_);
}

void LazyTrace::select_dead() {
  // Fresh (staged) entries are never dead in their first step, as in SparseTrace.
  doomed_.clear();
  if (params_.threshold == 0 || index_.empty()) return;
  if (count_up_to(bin_of(dead_below_)) == 0) return;  // nothing small enough to be dead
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
  const int cut = lowest_bin_reaching(excess);
  const std::size_t at_or_below = count_up_to(cut);
  std::size_t from_cut = excess - (cut > 0 ? count_up_to(cut - 1) : 0);  // >= 1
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
  const bool clamped = cut == 0 || cut == kBins - 1;  // (double) bins that lump exponents together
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
  const bool exact = cut + 1 < kBins;  // the edge test is exact for every bin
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
      magnitude_positions(s, n, cut > 0 ? lower_edge(cut) : Real(0), lower_edge(cut + 1), below, between);
  doomed_.insert(doomed_.end(), below, below + found.below);
  for (std::size_t c = 0; c < found.between; ++c) candidate(between[c]);
}

Real LazyTrace::lower_edge(int bin) noexcept {
  // The smallest magnitude whose bin is at least `bin`: bin_of(x) < bin exactly when
  // |x| < it, for 0 < bin < kBins (floats: up to the infinity bin 4080).
#ifdef HORDE_REAL_DOUBLE
  const int e = bin >> 4;
  if (e == 0) return 0x1p-126;  // bins 1..15 are empty (bin_of clamps there to 0)
  if (e >= 255) return 0x1p128;  // bins 4080..4094 are empty (bin_of clamps there to 4095)
  const std::uint64_t bits = (static_cast<std::uint64_t>(e - 127 + 1023) << 52) | (static_cast<std::uint64_t>(bin & 15) << 48);
  return std::bit_cast<double>(bits);
#else
  if (bin >= (0x7f800000 >> 19)) return std::numeric_limits<float>::infinity();
  return std::bit_cast<float>(static_cast<std::uint32_t>(bin) << 19);
#endif
}

std::size_t LazyTrace::refine_candidates(std::size_t from_cut) {
  // All candidates share the cut bin; the following bits of |stored|, a digit at a time,
  // order them further (a radix select). At each level those below the digit's cut are sure
  // losers, those above it stay, and only the entries at the cut go on:
  // candidates_ = [sure losers | still to be ordered]. Equal magnitudes end up together and
  // are ordered by index by the caller.
  std::size_t sure = 0;
  for (int level = 0; level < kLevels && candidates_.size() - sure > kRefineAbove; ++level) {
    std::fill(sub_bins_.begin(), sub_bins_.end(), 0u);
    for (std::size_t c = sure; c < candidates_.size(); ++c)
      ++sub_bins_[static_cast<std::size_t>(digit_of(candidates_[c].magnitude, level))];
    const std::size_t need = from_cut - sure;  // >= 1 losers still to find
    std::size_t below = 0;
    int cut = 0;
    while (below + sub_bins_[static_cast<std::size_t>(cut)] < need) below += sub_bins_[static_cast<std::size_t>(cut++)];
    if (sub_bins_[static_cast<std::size_t>(cut)] == candidates_.size() - sure) continue;  // one digit for all: next level
    const auto first = candidates_.begin() + static_cast<std::ptrdiff_t>(sure);
    auto end_below = std::partition(first, candidates_.end(),
                                    [&](const Candidate& c) { return digit_of(c.magnitude, level) < cut; });
    auto end_at = std::partition(end_below, candidates_.end(),
                                 [&](const Candidate& c) { return digit_of(c.magnitude, level) == cut; });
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

void LazyTrace::MagnitudeCounts::reset() noexcept {
  std::fill(count, count + kSlots, 0u);
  std::fill(used, used + kSlots, false);
  distinct = 0;
  overflow = false;
}

std::int32_t LazyTrace::MagnitudeCounts::slot(Real m) noexcept {
  if (overflow) return -1;
  if (!(m == m)) {  // NaN: no order by value
    overflow = true;
    return -1;
  }
  const auto bits = std::bit_cast<std::conditional_t<sizeof(Real) == 4, std::uint32_t, std::uint64_t>>(m);
  std::size_t h = static_cast<std::size_t>((static_cast<std::uint64_t>(bits) * 0x9E3779B97F4A7C15ull) >> 58);
  while (used[h] && magnitude[h] != m) h = (h + 1) & (kSlots - 1);
  if (!used[h]) {
    if (distinct == kMost) {
      overflow = true;
      return -1;
    }
    used[h] = true;
    magnitude[h] = m;
    ++distinct;
  }
  return static_cast<std::int32_t>(h);
}

std::size_t LazyTrace::MagnitudeCounts::ascending(Count* out) const {
  std::size_t d = 0;
  for (std::size_t h = 0; h < kSlots; ++h)
    if (count[h] != 0) out[d++] = {magnitude[h], count[h]};
  std::sort(out, out + d, [](const Count& a, const Count& b) { return a.magnitude < b.magnitude; });
  return d;
}

void LazyTrace::MagnitudeCounts::count_into(LazyTrace& trace, int sign) const noexcept {
  for (std::size_t h = 0; h < kSlots; ++h)
    if (count[h] != 0) trace.count(bin_of(magnitude[h]), sign * static_cast<int>(count[h]));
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

std::size_t LazyTrace::count_up_to(int bin) const noexcept {
  const int group = bin >> kGroupBits;
  std::size_t total = 0;
  for (int g = 0; g < group; ++g) total += groups_[static_cast<std::size_t>(g)];
  for (int b = group << kGroupBits; b <= bin; ++b) total += bins_[static_cast<std::size_t>(b)];
  return total;
}

int LazyTrace::lowest_bin_reaching(std::size_t rank) const noexcept {
  std::size_t total = 0;
  int g = 0;
  while (g < kGroups - 1 && total + groups_[static_cast<std::size_t>(g)] < rank)
    total += groups_[static_cast<std::size_t>(g++)];
  int b = g << kGroupBits;
  const int last = b + (1 << kGroupBits) - 1;
  while (b < last && total + bins_[static_cast<std::size_t>(b)] < rank) total += bins_[static_cast<std::size_t>(b++)];
  return b;
}

void LazyTrace::remove_at(std::size_t position) noexcept {
  count(bin_of(stored_[position]), -1);
  slot_[index_[position]] = kAbsent;
  const std::size_t last = index_.size() - 1;
  if (position != last) {
    index_[position] = index_[last];
    stored_[position] = stored_[last];
    mark_[position] = mark_[last];
    touched_[position] = touched_[last];
    slot_[index_[position]] = static_cast<std::int32_t>(position);
  }
  index_.pop_back();
  stored_.pop_back();
  mark_.pop_back();
  touched_.pop_back();
}

Real LazyTrace::dot(const Real* weights) const noexcept {
  Real sum = 0;
  for (std::size_t k = 0; k < index_.size(); ++k) sum += weights[index_[k]] * stored_[k];
  return scale_ * sum;
}

}  // namespace horde
