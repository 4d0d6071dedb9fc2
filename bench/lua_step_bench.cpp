// The per-step cost of Lua functions in a running Horde: N TD demons on Baird's
// counterexample whose cumulants are N distinct Lua functions of the state, against the same
// demons with N distinct built-in cumulants (`scaled`), and against N demons sharing one Lua
// function (evaluated once per step). The difference between the first two is what the Lua
// calls cost per step. Run from anywhere: build/bench/lua_step_bench
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "apps/horde/load_horde.h"
#include "core/horde/horde.h"

namespace horde {
namespace {

enum class Cumulants { distinct_lua, distinct_builtin, shared_lua };

// A Lua config of n TD demons whose cumulant k is `kind`.
std::string config_text(int n, Cumulants kind) {
  std::string r;
  switch (kind) {
    case Cumulants::distinct_lua: r = "{lua = 'function(s) return s.state * ' .. k .. ' end'}"; break;
    case Cumulants::distinct_builtin: r = "{type = 'scaled', signal = 'state', scale = k}"; break;
    case Cumulants::shared_lua: r = "{lua = 'function(s) return s.state * 2 end'}"; break;
  }
  return "local demons = {}\nfor k = 1, " + std::to_string(n) +
         " do\n  demons[k] = {name = 'd' .. k, learner = {type = 'td', alpha = 0.001},\n"
         "    question = {target = 'b', gamma = 0.9, r = " + r + "},\n"
         "    answer = {behaviour = 'b', features = 't', lambda = 0}}\nend\n"
         "return {environment = {type = 'baird'},\n"
         "        features = {t = {type = 'one_hot', signal = 'state', size = 7}},\n"
         "        policies = {b = {type = 'uniform'}}, demons = demons}\n";
}

void run(benchmark::State& state, Cumulants kind) {
  const int n = static_cast<int>(state.range(0));
  const auto path = std::filesystem::temp_directory_path() / ("horde_lua_step_" + std::to_string(getpid()) + ".lua");
  std::ofstream(path) << config_text(n, kind);
  LoadedHorde loaded = load_horde(path.string(), {}, true);
  std::filesystem::remove(path);
  if (!loaded.ok() || !loaded.compiled.ok()) {
    state.SkipWithError(loaded.config.diagnostics.report().c_str());
    return;
  }
  Horde horde(*loaded.compiled.model, *loaded.compiled.environment, 1);
  horde.start();
  for (auto _ : state) horde.step();
  state.counters["signals"] = static_cast<double>(loaded.compiled.derived_signals);
  state.counters["demons"] = n;
}

void BM_StepDistinctLuaCumulants(benchmark::State& state) { run(state, Cumulants::distinct_lua); }
void BM_StepDistinctBuiltinCumulants(benchmark::State& state) { run(state, Cumulants::distinct_builtin); }
void BM_StepSharedLuaCumulant(benchmark::State& state) { run(state, Cumulants::shared_lua); }
BENCHMARK(BM_StepDistinctLuaCumulants)->Arg(10)->Arg(100)->Arg(1000);
BENCHMARK(BM_StepDistinctBuiltinCumulants)->Arg(10)->Arg(100)->Arg(1000);
BENCHMARK(BM_StepSharedLuaCumulant)->Arg(10)->Arg(100)->Arg(1000);

}  // namespace
}  // namespace horde

BENCHMARK_MAIN();
