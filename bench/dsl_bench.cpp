// The config language: how long loading takes (a YAML config; a Lua config that generates
// 500 demons with loops; the same with validation against registries), and what one call
// of a Lua function costs (through protected_call, which resets the instruction budget and
// installs the traceback handler, and as a bare lua_pcall for comparison).
// Run from the project root: build/bench/dsl_bench
#include <benchmark/benchmark.h>
#include <lua.hpp>

#include "dsl/load_config.h"
#include "dsl/lua/lua_context.h"
#include "dsl/lua/lua_function.h"
#include "dsl/lua/protected_call.h"
#include "tests/dsl/fake_registries.h"

namespace horde {
namespace {

void BM_LoadYamlConfig(benchmark::State& state) {
  const LoadOptions options = testing::fake_options();
  for (auto _ : state) {
    LoadedConfig loaded = load_config("tests/dsl/data/minimal.yaml", {}, options);
    if (!loaded.ok()) state.SkipWithError("load failed (run from the project root)");
    benchmark::DoNotOptimize(loaded.spec);
  }
}
BENCHMARK(BM_LoadYamlConfig)->Unit(benchmark::kMillisecond);

void BM_LoadLuaConfig500Demons(benchmark::State& state) {
  const LoadOptions options = state.range(0) ? testing::fake_options() : LoadOptions{};
  for (auto _ : state) {
    LoadedConfig loaded = load_config("tests/dsl/data/generated.lua", {}, options);
    if (!loaded.ok()) state.SkipWithError("load failed (run from the project root)");
    benchmark::DoNotOptimize(loaded.spec);
  }
  state.SetLabel(state.range(0) ? "with registries" : "shape only");
}
BENCHMARK(BM_LoadLuaConfig500Demons)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// A compiled inline function and a state table {ball_dx = 0.5}, left on the stack.
struct InlineCall {
  LuaContext lua;
  Diagnostics diagnostics;
  Spec::FunctionPtr function;
  int state_table = 0;

  InlineCall() {
    function = lua.compile_inline("function(s) return s.ball_dx - 0.01 end", SourceLocation::in_file("b.yaml", 1, 1),
                                  KeyPath(), diagnostics);
    lua_State* L = lua.state()->get();
    lua_newtable(L);
    lua_pushnumber(L, 0.5);
    lua_setfield(L, -2, "ball_dx");
    state_table = lua_gettop(L);
  }
};

void BM_CallLuaFunctionProtected(benchmark::State& state) {
  InlineCall call;
  LuaState& lua = *call.lua.state();
  lua_State* L = lua.get();
  double sum = 0;
  for (auto _ : state) {
    call.function->push(L);
    lua_pushvalue(L, call.state_table);
    if (protected_call(lua, 1, 1)) state.SkipWithError("call failed");
    sum += lua_tonumber(L, -1);
    lua_pop(L, 1);
  }
  benchmark::DoNotOptimize(sum);
}
BENCHMARK(BM_CallLuaFunctionProtected);

void BM_CallLuaFunctionBarePcall(benchmark::State& state) {
  InlineCall call;
  lua_State* L = call.lua.state()->get();
  lua_sethook(L, nullptr, 0, 0);
  double sum = 0;
  for (auto _ : state) {
    call.function->push(L);
    lua_pushvalue(L, call.state_table);
    if (lua_pcall(L, 1, 1, 0) != LUA_OK) state.SkipWithError("call failed");
    sum += lua_tonumber(L, -1);
    lua_pop(L, 1);
  }
  benchmark::DoNotOptimize(sum);
}
BENCHMARK(BM_CallLuaFunctionBarePcall);

}  // namespace
}  // namespace horde

BENCHMARK_MAIN();
