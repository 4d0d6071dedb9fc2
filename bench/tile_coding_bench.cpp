// Cost of one feature vector for the paper's layouts: 18 (3v3) or 38 (7v7) state variables,
// each tiled alone by 16 tilings, plus a bias, hashed into 10^6 + 1. Inputs follow a random
// walk over the variables' ranges (precomputed, so the walk is not timed). Target: <= 3 us
// for 288 tiles.
//   build-features/bench/tile_coding_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

#include "core/features/action_features.h"
#include "core/features/tile_coder.h"
#include "core/rng.h"

namespace horde {
namespace {

constexpr std::size_t kSteps = 4096;  // precomputed input vectors, cycled through

// Variable i on [0, 10 + i] with 16 tiles, each tiled alone by 16 tilings; every fourth wraps.
TileCoderConfig paper_layout(Index variables, bool count_collisions) {
  TileCoderConfig config;
  config.input_count = variables;
  config.memory = 1000001;
  config.bias = true;
  config.count_collisions = count_collisions;
  for (Index i = 0; i < variables; ++i)
    config.groups.push_back(
        {.variables = {{.input = i, .min = 0, .max = 10.0 + i, .resolution = 16, .wrap = i % 4 == 3}}, .tilings = 16});
  return config;
}

// kSteps x variables inputs: a reflected random walk with steps of 2% of each range.
std::vector<double> random_walk(const TileCoderConfig& config) {
  Rng rng = Rng::stream(1, "tile_coding_bench");
  const Index n = config.input_count;
  std::vector<double> x(kSteps * n);
  for (Index i = 0; i < n; ++i) {
    const TileVariable& v = config.groups[i].variables[0];
    double value = rng.uniform(v.min, v.max);
    for (std::size_t t = 0; t < kSteps; ++t) {
      value += rng.normal(0, 0.02 * (v.max - v.min));
      value = std::clamp(value, v.min, v.max);
      x[t * n + i] = value;
    }
  }
  return x;
}

void encode(benchmark::State& state, Index variables, bool count_collisions) {
  const TileCoderConfig config = paper_layout(variables, count_collisions);
  const TileCoder coder(config);
  const std::vector<double> inputs = random_walk(config);
  SparseVector phi = coder.make_output();
  std::size_t t = 0;
  for (auto _ : state) {
    coder.encode(inputs.data() + t * variables, phi);
    benchmark::DoNotOptimize(phi.indices());
    benchmark::ClobberMemory();
    t = (t + 1) % kSteps;
  }
  state.counters["tiles"] = static_cast<double>(coder.active_count() - 1);
  state.counters["ns/tile"] = benchmark::Counter(static_cast<double>(state.iterations() * (coder.active_count() - 1)),
                                                 benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_TileCoder18x16(benchmark::State& state) { encode(state, 18, false); }
void BM_TileCoder38x16(benchmark::State& state) { encode(state, 38, false); }
void BM_TileCoder18x16CountingCollisions(benchmark::State& state) { encode(state, 18, true); }
BENCHMARK(BM_TileCoder18x16);
BENCHMARK(BM_TileCoder38x16);
BENCHMARK(BM_TileCoder18x16CountingCollisions);

// φ(s, a) for all 12 actions from an 18 x 16 + bias state vector (Greedy-GQ's argmax input).
void BM_ActionFeatures12Actions(benchmark::State& state) {
  const Index actions = 12;
  TileCoderConfig config = paper_layout(18, false);
  config.memory = state_memory_for(1000001, actions);
  const TileCoder coder(config);
  const ActionFeatures action_features(coder.memory(), actions);
  const std::vector<double> inputs = random_walk(config);
  SparseVector phi = coder.make_output();
  std::vector<SparseVector> out(actions, SparseVector(coder.active_count()));
  std::size_t t = 0;
  for (auto _ : state) {
    coder.encode(inputs.data() + t * 18, phi);
    action_features.encode_all(phi, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    t = (t + 1) % kSteps;
  }
}
BENCHMARK(BM_ActionFeatures12Actions);

}  // namespace
}  // namespace horde

BENCHMARK_MAIN();
