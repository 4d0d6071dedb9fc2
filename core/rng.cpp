#include "core/rng.h"

#include <cmath>

namespace horde {
namespace {

__extension__ typedef unsigned __int128 uint128;  // for Lemire's method

constexpr std::uint64_t rotl(std::uint64_t x, int k) noexcept { return (x << k) | (x >> (64 - k)); }

template <class P>
std::size_t categorical_impl(Rng& rng, const P* p, std::size_t n) noexcept {
  double total = 0;
  for (std::size_t k = 0; k < n; ++k) total += static_cast<double>(p[k]);
  double u = rng.uniform() * total;
  std::size_t last_positive = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (p[k] <= 0) continue;
    last_positive = k;
    u -= static_cast<double>(p[k]);
    if (u < 0) return k;
  }
  return last_positive;  // rounding left u >= 0: the last action with mass
}

}  // namespace

std::uint64_t hash_name(std::string_view name) noexcept {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : name) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::uint64_t mix64(std::uint64_t x) noexcept {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

Rng::Rng(std::uint64_t seed) noexcept {
  std::uint64_t x = seed;
  for (auto& s : s_) {
    x = mix64(x);
    s = x;
  }
}

Rng Rng::stream(std::uint64_t seed, std::string_view name) noexcept {
  return Rng(mix64(seed) ^ hash_name(name));
}

Rng Rng::stream(std::uint64_t seed, std::string_view name, std::uint64_t k) noexcept {
  return Rng(mix64(mix64(seed) ^ hash_name(name)) ^ mix64(k + 0x632be59bd9b4e019ull));
}

std::uint64_t Rng::next_u64() noexcept {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Rng::uniform() noexcept { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

double Rng::uniform(double lo, double hi) noexcept { return lo + (hi - lo) * uniform(); }

std::uint64_t Rng::below(std::uint64_t n) noexcept {
  // Lemire's multiply-and-reject: unbiased, one multiplication in the common case.
  uint128 m = static_cast<uint128>(next_u64()) * n;
  std::uint64_t low = static_cast<std::uint64_t>(m);
  if (low < n) {
    const std::uint64_t threshold = (0 - n) % n;
    while (low < threshold) {
      m = static_cast<uint128>(next_u64()) * n;
      low = static_cast<std::uint64_t>(m);
    }
  }
  return static_cast<std::uint64_t>(m >> 64);
}

bool Rng::bernoulli(double p) noexcept { return uniform() < p; }

double Rng::normal() noexcept {
  if (has_spare_normal_) {
    has_spare_normal_ = false;
    return spare_normal_;
  }
  double u, v, s;
  do {
    u = 2 * uniform() - 1;
    v = 2 * uniform() - 1;
    s = u * u + v * v;
  } while (s >= 1 || s == 0);
  const double f = std::sqrt(-2 * std::log(s) / s);
  spare_normal_ = v * f;
  has_spare_normal_ = true;
  return u * f;
}

double Rng::normal(double mean, double sd) noexcept { return mean + sd * normal(); }

std::size_t Rng::categorical(const double* p, std::size_t n) noexcept { return categorical_impl(*this, p, n); }
std::size_t Rng::categorical(const float* p, std::size_t n) noexcept { return categorical_impl(*this, p, n); }

}  // namespace horde
