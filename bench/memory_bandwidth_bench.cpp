// This machine's memory bandwidth, STREAM style (McCalpin's copy and triad kernels, our
// own code): float arrays far larger than any cache (3 × 512 MB for triad), split into
// contiguous halves across one or two threads of core/horde/thread_pool.h. The first
// argument is the size of each array in KB: 512 MB measures memory; 8 MB (three arrays,
// beyond the 1 MB L2, within a 32 MB L3) what a bank whose weights stay in L3 can hope for;
// 256 KB stays in L2 (there a two-thread batch's wake-up, a few µs, is part of the time). The "bytes/s"
// counter counts what the kernel reads and writes (copy: 8 bytes per element, triad: 12),
// not the extra read a write-allocate costs, as STREAM does. docs/PERFORMANCE.md compares
// the demon banks' bytes per step against these numbers.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/horde/thread_pool.h"
#include "core/rng.h"

namespace horde {
namespace {

constexpr std::size_t kElements = std::size_t{1} << 27;  // 128 Mi floats = 512 MB per array

struct Arrays {
  std::vector<float> a, b, c;
  Arrays() : a(kElements, 1.0f), b(kElements, 2.0f), c(kElements, 0.5f) {}  // every page touched up front
};

Arrays& arrays() {
  static Arrays instance;
  return instance;
}

// Elements per array for a benchmark whose first argument is the array size in KB.
std::size_t elements(const benchmark::State& state) {
  return static_cast<std::size_t>(state.range(0)) * 1024 / sizeof(float);
}

// Runs body(begin, end) over [0, n) split into `threads` contiguous parts.
template <class Body>
void split(ThreadPool& pool, std::size_t threads, std::size_t n, Body body) {
  pool.run(threads, [&](std::size_t part) { body(n * part / threads, n * (part + 1) / threads); });
}

void BM_Copy(benchmark::State& state) {
  const auto threads = static_cast<std::size_t>(state.range(1));
  const std::size_t n = elements(state);
  ThreadPool pool(threads);
  Arrays& m = arrays();
  for (auto _ : state) {
    split(pool, threads, n, [&](std::size_t lo, std::size_t hi) {
      for (std::size_t i = lo; i < hi; ++i) m.c[i] = m.a[i];
    });
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * n * 2 * sizeof(float)));
}

void BM_Triad(benchmark::State& state) {
  const auto threads = static_cast<std::size_t>(state.range(1));
  const std::size_t n = elements(state);
  ThreadPool pool(threads);
  Arrays& m = arrays();
  const float s = 3.0f;
  for (auto _ : state) {
    split(pool, threads, n, [&](std::size_t lo, std::size_t hi) {
      for (std::size_t i = lo; i < hi; ++i) m.a[i] = m.b[i] + s * m.c[i];
    });
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * n * 3 * sizeof(float)));
}

// Read-modify-write of one array (a[i] += s·b[i] is the banks' inner loop): 12 bytes per element.
void BM_Update(benchmark::State& state) {
  const auto threads = static_cast<std::size_t>(state.range(1));
  const std::size_t n = elements(state);
  ThreadPool pool(threads);
  Arrays& m = arrays();
  const float s = 1e-7f;
  for (auto _ : state) {
    split(pool, threads, n, [&](std::size_t lo, std::size_t hi) {
      for (std::size_t i = lo; i < hi; ++i) m.a[i] += s * m.b[i];
    });
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * n * 3 * sizeof(float)));
}

// Args: {KB per array, threads}: 512 MB (memory), 8 MB (L3), 256 KB (L2).
void sizes(benchmark::internal::Benchmark* b) {
  b->ArgsProduct({{512 << 10, 8 << 10, 256}, {1, 2}})->Unit(benchmark::kMicrosecond)->UseRealTime()->MinTime(1);
}
// The cold cache lines of a per-demon GTD(λ) step at the paper's sizes, alone: a read-modify-
// write of θ_i, w_i and the trace's slot_i for `touches` random indices i (about 58 features
// new in φ' and 58 evicted entries a step: 116) in three arrays of 10^6 + 1 entries, with
// nothing else to do, so the CPU overlaps as many misses as it can: a floor for any design
// that keeps θ, w and the slots apart. docs/PERFORMANCE.md compares the learners with it.
void BM_RandomLineTouches(benchmark::State& state) {
  const auto touches = static_cast<std::size_t>(state.range(0));
  constexpr std::size_t kWeights = 1000001, kStream = std::size_t{1} << 20;
  std::vector<float> theta(kWeights, 0.0f), w(kWeights, 0.0f);
  std::vector<std::int32_t> slot(kWeights, -1);
  std::vector<std::uint32_t> index(kStream);
  Rng rng(3);
  for (std::uint32_t& i : index) i = static_cast<std::uint32_t>(rng.below(kWeights));
  std::size_t next = 0;
  for (auto _ : state) {
    for (std::size_t k = 0; k < touches; ++k) {
      const std::uint32_t i = index[next++ & (kStream - 1)];
      theta[i] += 1e-3f;
      w[i] += 1e-3f;
      slot[i] ^= 1;
    }
    benchmark::ClobberMemory();
  }
  state.counters["lines/step"] = static_cast<double>(3 * touches);
}
BENCHMARK(BM_RandomLineTouches)->Arg(116)->Arg(58);

BENCHMARK(BM_Copy)->Apply(sizes);
BENCHMARK(BM_Triad)->Apply(sizes);
BENCHMARK(BM_Update)->Apply(sizes);

}  // namespace
}  // namespace horde

BENCHMARK_MAIN();
