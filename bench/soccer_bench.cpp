// Speed of the 2D soccer simulator (docs/PERFORMANCE.md, soccer section): one full game
// (30 000 cycles, logging off) per iteration, hand-tuned team against the marking team.
//   build-soccer/bench/soccer_bench --benchmark_min_time=2
#include <benchmark/benchmark.h>

#include "soccer/game.h"
#include "soccer/role_environment.h"
#include "soccer/team.h"

namespace {

using namespace horde::soccer;

void BM_FullGame(benchmark::State& state) {
  const SimParams params;
  const TeamSpec left = team_preset("hand_tuned"), right = team_preset("marker");
  GameOptions options;
  options.team_size = static_cast<int>(state.range(0));
  std::uint64_t game = 0;
  int goals = 0;
  for (auto _ : state) {
    options.game_index = game++;
    Game g(params, left, right, options);
    const GameResult r = g.play();
    goals += r.goals[0] + r.goals[1];
    benchmark::DoNotOptimize(goals);
  }
  state.counters["games/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["cycles/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * params.clock.game_cycles, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FullGame)->Arg(3)->Arg(5)->Arg(7)->Arg(11)->Unit(benchmark::kMillisecond);

// The learning environment: a full game with external roles chosen every 2 s (state
// variables extracted for every deciding agent), as the future horde adapter will run it.
void BM_RoleEnvironmentGame(benchmark::State& state) {
  const SimParams params;
  RoleEnvironmentConfig config;
  config.team_size = static_cast<int>(state.range(0));
  config.variables = {1, config.team_size, config.team_size};
  RoleEnvironment env(params, config);
  std::uint64_t game = 0;
  for (auto _ : state) {
    env.start_game(game++);
    int decisions = 0;
    while (env.advance()) {
      for (const AgentStep& a : env.agents()) {
        if (!a.must_act) continue;
        env.act(a.slot, (a.slot + decisions) % kChoosableRoles);
        ++decisions;
      }
    }
    benchmark::DoNotOptimize(decisions);
  }
  state.counters["games/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RoleEnvironmentGame)->Arg(3)->Arg(5)->Arg(7)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
