// The project's one random number generator and its distributions. Written here, not taken
// from <random>'s distributions, so that a seed gives the same numbers on every platform
// and standard library. Engine: xoshiro256** seeded through splitmix64.
#pragma once

#include <cstdint>
#include <string_view>

namespace horde {

// 64-bit FNV-1a of a name; stable across platforms (used to derive named streams).
std::uint64_t hash_name(std::string_view name) noexcept;
// splitmix64 step: a bijective mix of x (used for seeding and stream derivation).
std::uint64_t mix64(std::uint64_t x) noexcept;

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0) noexcept;
  // An independent stream for (seed, name): every consumer of randomness gets its own.
  static Rng stream(std::uint64_t seed, std::string_view name) noexcept;
  // An independent stream for (seed, name, k): per-agent or per-game streams.
  static Rng stream(std::uint64_t seed, std::string_view name, std::uint64_t k) noexcept;

  std::uint64_t next_u64() noexcept;                 // 64 uniform random bits
  double uniform() noexcept;                         // [0, 1), 53-bit resolution
  double uniform(double lo, double hi) noexcept;     // [lo, hi)
  std::uint64_t below(std::uint64_t n) noexcept;     // uniform integer in [0, n), unbiased; n >= 1
  bool bernoulli(double p) noexcept;                 // true with probability p
  double normal() noexcept;                          // standard normal (Marsaglia polar method)
  double normal(double mean, double sd) noexcept;    // mean + sd * normal()
  // Index k in [0, n) with probability p[k] / sum(p); p[k] >= 0 with a positive sum.
  std::size_t categorical(const double* p, std::size_t n) noexcept;
  std::size_t categorical(const float* p, std::size_t n) noexcept;

 private:
  std::uint64_t s_[4];          // xoshiro256** state
  double spare_normal_ = 0;     // second value of the polar method
  bool has_spare_normal_ = false;
};

}  // namespace horde
