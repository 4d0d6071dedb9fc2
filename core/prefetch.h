// Software prefetch that the optimiser cannot drop. GCC counts __builtin_prefetch as free of
// side effects, so a function made only of prefetch loops can be judged pure and its calls
// deleted. That happened to TracedWeights::prefetch when a second loop made it too big to
// inline early: GTD(λ) lost its prefetches without a warning. A volatile asm is always kept.
#pragma once

namespace horde {

// Starts loading the cache line holding *p into all cache levels, for reading soon.
inline void prefetch_for_read(const void* p) noexcept {
#if defined(__x86_64__) || defined(__i386__)
  asm volatile("prefetcht0 %0" : : "m"(*static_cast<const char*>(p)));
#else
  __builtin_prefetch(p);
#endif
}

}  // namespace horde
