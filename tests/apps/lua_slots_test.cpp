// Function slots compile to shared signals: identical Lua functions (and identical constants)
// become one signal, evaluated once per step however many demons use it. Checked with a Lua
// cumulant that counts its own calls in a global.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "apps/horde/load_horde.h"
#include "core/horde/horde.h"

namespace horde {
namespace {

namespace fs = std::filesystem;

// A Lua config of `demons` TD demons on Baird (a continuing task: one observation per step)
// whose cumulants are all the same counting function.
fs::path write_counting_config(int demons) {
  const fs::path path = fs::temp_directory_path() / ("horde_lua_slots_" + std::to_string(getpid()) + ".lua");
  std::ofstream(path) << "local demons = {}\n"
                         "for k = 1, " << demons << " do\n"
                         "  demons[k] = {name = 'd' .. k, learner = {type = 'td', alpha = 0.01},\n"
                         "    question = {target = 'b', gamma = 0.9,\n"
                         "                r = {lua = 'function(s) calls = (calls or 0) + 1; return calls end'}},\n"
                         "    answer = {behaviour = 'b', features = 't', lambda = 0}}\n"
                         "end\n"
                         "return {environment = {type = 'baird'},\n"
                         "        features = {t = {type = 'one_hot', signal = 'state', size = 7}},\n"
                         "        policies = {b = {type = 'uniform'}}, demons = demons}\n";
  return path;
}

TEST(LuaSlots, IdenticalFunctionsAreOneSignalEvaluatedOncePerStep) {
  const fs::path path = write_counting_config(100);
  LoadedHorde loaded = load_horde(path.string(), {}, true);
  fs::remove(path);
  ASSERT_TRUE(loaded.ok() && loaded.compiled.ok()) << loaded.config.diagnostics.report();
  const HordeModel& model = *loaded.compiled.model;
  ASSERT_EQ(model.demons().size(), 100u);
  for (const CompiledDemon& d : model.demons()) {
    EXPECT_EQ(d.reward, model.demons()[0].reward);  // one cumulant signal for all
    EXPECT_EQ(d.gamma, model.demons()[0].gamma);    // one constant 0.9
  }
  // The derived signals: the Lua cumulant and the constants γ = 0.9, z = 0, λ = 0 / I = 1.
  EXPECT_LE(loaded.compiled.derived_signals, 4u);
  Horde horde(model, *loaded.compiled.environment, 1);
  horde.start();  // observes S_0: the first call
  for (int t = 0; t < 10; ++t) horde.step();
  // 11 observations, 11 calls: not 1100.
  EXPECT_EQ(horde.signals()[model.demons()[0].reward], 11.0);
}

}  // namespace
}  // namespace horde
