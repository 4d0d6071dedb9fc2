// A std::vector whose storage starts on a 64-byte cache line. The banks' per-demon arrays
// (δ, vᵀφ, pending sums...) are split between threads at cache-line boundaries
// (PredictionBank::part_begin); that only keeps two threads off one line if the arrays
// start on a line too. Unaligned, the line at each split was written by both threads once per
// synced row: W1 with 100 demons took 0.28 ms per step on 2 threads, aligned 0.18 ms
// (docs/PERFORMANCE.md, "Threads").
#pragma once

#include <cstddef>
#include <new>
#include <vector>

namespace horde {

inline constexpr std::size_t kCacheLine = 64;  // bytes

template <class T>
struct LineAlignedAllocator {
  using value_type = T;
  LineAlignedAllocator() noexcept = default;
  template <class U>
  LineAlignedAllocator(const LineAlignedAllocator<U>&) noexcept {}  // NOLINT: rebinding is implicit
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t{kCacheLine})); }
  void deallocate(T* p, std::size_t) noexcept { ::operator delete(p, std::align_val_t{kCacheLine}); }
  template <class U>
  bool operator==(const LineAlignedAllocator<U>&) const noexcept { return true; }
};

template <class T>
using LineAlignedVector = std::vector<T, LineAlignedAllocator<T>>;

}  // namespace horde
