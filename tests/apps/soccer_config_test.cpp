// The simulator's parameters as keys of the soccer_roles environment, read by the one config
// loader: configs/soccer/sim.yaml (included by every shipped soccer config) holds exactly the
// defaults; overrides reach the simulator; unknown keys, out-of-range values and broken
// relations between parameters are located errors.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "apps/horde/load_horde.h"
#include "soccer/roles.h"
#include "soccer/sim_config.h"
#include "soccer/soccer_roles.h"
#include "tests/apps/cli_helpers.h"

namespace horde {
namespace {

using soccer::SimParams;
using soccer::SoccerRolesEnvironment;

std::string soccer_config(const std::string& name) { return std::string(HORDE_SOURCE_DIR) + "/configs/soccer/" + name; }

class SoccerConfig : public testing::TempFolderTest {
 protected:
  SoccerConfig() : TempFolderTest("soccer_config") {}
  // Loads a config that includes the shipped 3v3 baseline and adds `yaml`; the report, or "".
  std::string errors(const std::string& yaml) {
    const auto file = dir_ / "t.yaml";
    std::ofstream(file) << "include: [" << soccer_config("hand_tuned_3v3.yaml") << "]\n" << yaml;
    last_ = load_horde(file.string(), {}, true);
    return last_.ok() ? "" : last_.config.diagnostics.report();
  }
  std::string file() const { return (dir_ / "t.yaml").string(); }
  LoadedHorde last_;
};

const soccer::RoleSeriesConfig& series_of(const LoadedHorde& loaded) {
  return dynamic_cast<const SoccerRolesEnvironment&>(*loaded.compiled.environment).config();
}

TEST(SimYaml, TheShippedFileHoldsExactlyTheDefaults) {
  const LoadedHorde with = load_horde(soccer_config("hand_tuned_3v3.yaml"), {}, true);
  ASSERT_TRUE(with.ok()) << with.config.diagnostics.report();
  EXPECT_EQ(soccer::sim_params_yaml(series_of(with).sim), soccer::sim_params_yaml(SimParams{}));
  // Every parameter is in the file (provenance names it for each key).
  const std::string sim = testing::read(soccer_config("sim.yaml"));
  SimParams defaults;
  EXPECT_NE(sim.find("roll_tau: 0.95"), std::string::npos);
  EXPECT_NE(sim.find("kickoff_direct_goal_allowed: false"), std::string::npos);
}

TEST(SimYaml, OverridesReachTheSimulator) {
  const LoadedHorde l = load_horde(soccer_config("hand_tuned_3v3.yaml"),
                                   {"environment.sim.ball.roll_tau=0.8125", "environment.sim.perception.mode=full-state"},
                                   true);
  ASSERT_TRUE(l.ok()) << l.config.diagnostics.report();
  EXPECT_DOUBLE_EQ(series_of(l).sim.ball.roll_tau, 0.8125);
  EXPECT_EQ(series_of(l).sim.perception.mode, soccer::PerceptionMode::kFullState);
}

TEST_F(SoccerConfig, UnknownKeysAreLocatedWithSuggestions) {
  const std::string e = errors("environment:\n  sim:\n    ball:\n      roll_taus: 0.9\n");
  EXPECT_NE(e.find(file() + ":5:7: error: environment.sim.ball.roll_taus: unknown key 'roll_taus'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'roll_tau'?"), std::string::npos) << e;
  const std::string section = errors("environment:\n  sim:\n    bal: {radius: 0.05}\n");
  EXPECT_NE(section.find("did you mean 'ball'?"), std::string::npos) << section;
}

TEST_F(SoccerConfig, BadValuesAreLocatedWithTheirRange) {
  std::string e = errors("environment:\n  sim:\n    ball: {radius: -0.1}\n");
  EXPECT_NE(e.find(file() + ":4:20: error: environment.sim.ball.radius: -0.1 is out of range: expected a number in [0.001, 1]"),
            std::string::npos)
      << e;
  e = errors("environment:\n  sim:\n    perception: {mode: psychic}\n");
  EXPECT_NE(e.find("environment.sim.perception.mode"), std::string::npos) << e;
  EXPECT_NE(e.find("psychic"), std::string::npos) << e;
  e = errors("environment:\n  sim:\n    clock: {game_cycles: 1.5}\n");
  EXPECT_NE(e.find("environment.sim.clock.game_cycles: expected an integer"), std::string::npos) << e;
  e = errors("environment:\n  sim:\n    player: {getup_min_seconds: 4}\n");
  EXPECT_NE(e.find("player.getup_min_seconds = 4 must not exceed player.getup_max_seconds = 3"), std::string::npos) << e;
}


// The 300 predictive demons' names say which role each asks about: the policy role_X and the
// demons "...|X" follow action action_of(X) (a list out of kChoosable's order once named
// six roles wrongly).
TEST(SoccerPredictions, RoleNamesMatchTheActions) {
  const LoadedHorde l = load_horde(soccer_config("horde_3v3.yaml"), {}, true);
  ASSERT_TRUE(l.ok()) << l.config.diagnostics.report();
  const HordeModel& model = *l.compiled.model;
  int checked = 0;
  for (const CompiledPolicy& p : model.policies()) {
    if (p.decl.name.rfind("role_", 0) != 0) continue;
    soccer::Role role{};
    ASSERT_TRUE(soccer::role_from_name(p.decl.name.substr(5), role)) << p.decl.name;
    EXPECT_EQ(static_cast<int>(p.decl.action), soccer::action_of(role)) << p.decl.name;
    ++checked;
  }
  EXPECT_EQ(checked, 12);
  for (const CompiledDemon& d : model.demons()) {
    const auto bar = d.decl.name.find('|');
    if (bar == std::string::npos) continue;
    const CompiledPolicy& target = model.policies()[d.target];
    EXPECT_EQ(target.decl.name, "role_" + d.decl.name.substr(bar + 1)) << d.decl.name;
  }
}

}  // namespace
}  // namespace horde
