// The logarithmic bins of a LazyTrace's stored magnitudes (core/learners/lazy_trace.h) and their
// histogram, kept up to date wherever an entry changes, so that the cap's cut is found without
// ordering the entries: bin_of(|x|) takes the exponent and 4 mantissa bits of x (16 bins per
// octave), monotone in |x|; digit_of orders entries further inside one bin; 4096 bins are
// summed in 64 groups, so that a rank is located in two short scans. Doubles use the float
// bins (their exponent re-biased to 8 bits, clamped at both ends).
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/real.h"

namespace horde {

class TraceHistogram {
 public:
  static constexpr int kBinBits = 12;                 // 4096 logarithmic bins
  static constexpr int kBins = 1 << kBinBits;
  static constexpr int kGroupBits = 6;                // bins are summed in groups of 64 for fast scans
  static constexpr int kGroups = kBins >> kGroupBits;
  static constexpr int kBinsPerOctave = 16;           // a bin is 4 bits of mantissa under the exponent
  static constexpr int kFirstNormal = 16;             // bins [kFirstNormal, kFirstNonFinite) hold the normal
  static constexpr int kFirstNonFinite = 255 * 16;    // finite magnitudes of float range (a shift moves them)
  static constexpr int kLevels = sizeof(Real) == 4 ? 2 : 5;  // digit levels below the bin

  static int bin_of(Real stored) noexcept;               // 8 exponent and 4 mantissa bits of |stored|: monotone
  static int digit_of(Real stored, int level) noexcept;  // level-th group of bits below the bin's: monotone inside it
  static Real lower_edge(int bin) noexcept;              // smallest |x| with bin_of(x) >= bin

  // The two arrays as one value, for a loop that keeps them in registers (LazyTrace::StoredArrays).
  struct Counter {
    std::uint32_t* bins;
    std::uint32_t* groups;
    void count(int bin, int delta) const noexcept;  // entries in bin += delta
  };

  TraceHistogram() : bins_(kBins, 0), groups_(kGroups, 0) {}  // every bin empty
  Counter counter() noexcept { return {bins_.data(), groups_.data()}; }
  void count(int bin, int delta) noexcept { counter().count(bin, delta); }  // entries in bin += delta
  std::size_t count_up_to(int bin) const noexcept;           // #entries in bins <= bin
  int lowest_bin_reaching(std::size_t rank) const noexcept;  // smallest b with #entries in bins <= b >= rank
  void clear() noexcept;                                     // every bin empty
  void shift(int low, int high, int by) noexcept;            // bins [low, high] (all in use) move by `by`; groups recounted
  bool well_formed() const noexcept { return bins_.size() == kBins && groups_.size() == kGroups; }  // after a load

  // Checkpoints (core/learners/learner_state.cpp): the members save and load move.
  template <class Self, class Archive>
  static void fields(Self& self, Archive& a) {
    a.io(self.bins_);
    a.io(self.groups_);
  }

 private:
  std::vector<std::uint32_t> bins_;    // entries per bin
  std::vector<std::uint32_t> groups_;  // sums of bins_ over groups of 64
};

inline int TraceHistogram::bin_of(Real stored) noexcept {
#ifdef HORDE_REAL_DOUBLE
  // The float bins below for a double: its exponent re-biased to 8 bits, clamped at both ends.
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(stored) & 0x7fffffffffffffffull;
  const int e = static_cast<int>(bits >> 52) - 1023 + 127;
  const int b = (e << 4) | static_cast<int>((bits >> 48) & 15);
  return e <= 0 ? 0 : (e >= 255 ? kBins - 1 : b);
#else
  // The bits of a non-negative float order like the float: the top 12 bits after the sign
  // (exponent and 4 mantissa bits) are a logarithmic bin.
  return static_cast<int>((std::bit_cast<std::uint32_t>(stored) & 0x7fffffffu) >> 19);
#endif
}

inline int TraceHistogram::digit_of(Real stored, int level) noexcept {
  // Below the bin's top bits, the rest of |stored|'s bits in groups of at most 11, from the
  // most significant: inside one bin they order entries exactly like |stored| does.
#ifdef HORDE_REAL_DOUBLE
  static constexpr int kShift[kLevels] = {37, 26, 15, 4, 0};
  static constexpr std::uint64_t kMask[kLevels] = {2047, 2047, 2047, 2047, 15};
  return static_cast<int>((std::bit_cast<std::uint64_t>(stored) >> kShift[level]) & kMask[level]);
#else
  static constexpr int kShift[kLevels] = {8, 0};
  static constexpr std::uint32_t kMask[kLevels] = {2047, 255};
  return static_cast<int>((std::bit_cast<std::uint32_t>(stored) >> kShift[level]) & kMask[level]);
#endif
}

inline void TraceHistogram::Counter::count(int bin, int delta) const noexcept {
  bins[static_cast<std::size_t>(bin)] += static_cast<std::uint32_t>(delta);
  groups[static_cast<std::size_t>(bin >> kGroupBits)] += static_cast<std::uint32_t>(delta);
}

}  // namespace horde
