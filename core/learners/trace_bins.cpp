#include "core/learners/trace_bins.h"

#include <algorithm>
#include <cstring>
#include <limits>

namespace horde {

Real TraceHistogram::lower_edge(int bin) noexcept {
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

std::size_t TraceHistogram::count_up_to(int bin) const noexcept {
  const int group = bin >> kGroupBits;
  std::size_t total = 0;
  for (int g = 0; g < group; ++g) total += groups_[static_cast<std::size_t>(g)];
  for (int b = group << kGroupBits; b <= bin; ++b) total += bins_[static_cast<std::size_t>(b)];
  return total;
}

int TraceHistogram::lowest_bin_reaching(std::size_t rank) const noexcept {
  std::size_t total = 0;
  int g = 0;
  while (g < kGroups - 1 && total + groups_[static_cast<std::size_t>(g)] < rank)
    total += groups_[static_cast<std::size_t>(g++)];
  int b = g << kGroupBits;
  const int last = b + (1 << kGroupBits) - 1;
  while (b < last && total + bins_[static_cast<std::size_t>(b)] < rank) total += bins_[static_cast<std::size_t>(b++)];
  return b;
}

void TraceHistogram::clear() noexcept {
  std::fill(bins_.begin(), bins_.end(), 0u);
  std::fill(groups_.begin(), groups_.end(), 0u);
}

void TraceHistogram::shift(int low, int high, int by) noexcept {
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

}  // namespace horde
