#include "core/learners/magnitude_counts.h"

#include <algorithm>
#include <bit>
#include <type_traits>

namespace horde {

void MagnitudeCounts::reset() noexcept {
  std::fill(count, count + kSlots, 0u);
  std::fill(used, used + kSlots, false);
  distinct = 0;
  overflow = false;
}

std::int32_t MagnitudeCounts::slot(Real m) noexcept {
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

std::size_t MagnitudeCounts::ascending(Count* out) const {
  std::size_t d = 0;
  for (std::size_t h = 0; h < kSlots; ++h)
    if (count[h] != 0) out[d++] = {magnitude[h], count[h]};
  std::sort(out, out + d, [](const Count& a, const Count& b) { return a.magnitude < b.magnitude; });
  return d;
}

void MagnitudeCounts::count_into(TraceHistogram& histogram, int sign) const noexcept {
  for (std::size_t h = 0; h < kSlots; ++h)
    if (count[h] != 0) histogram.count(TraceHistogram::bin_of(magnitude[h]), sign * static_cast<int>(count[h]));
}

}  // namespace horde
