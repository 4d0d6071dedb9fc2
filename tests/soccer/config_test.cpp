// Rule constants and the YAML parameter file: defaults equal SOCCER.md and sim.yaml, and bad
// files fail with file:line messages.
#include <gtest/gtest.h>

#include <string>

#include "soccer/config_error.h"
#include "soccer/field.h"
#include "soccer/match_config.h"
#include "soccer/sim_config.h"

namespace horde::soccer {
namespace {

std::string error_of(const std::string& yaml) {
  try {
    parse_sim_params(yaml, "test.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(RuleConstants, DefaultsAreThoseOfSoccerMd) {
  const SimParams p;
  EXPECT_DOUBLE_EQ(p.clock.cycle_seconds, 0.02);
  EXPECT_EQ(p.clock.vision_period_cycles, 3);
  EXPECT_EQ(p.clock.role_decision_cycles, 100);
  EXPECT_EQ(p.clock.game_cycles, 30000);
  EXPECT_DOUBLE_EQ(p.field.length, 30);
  EXPECT_DOUBLE_EQ(p.field.width, 20);
  EXPECT_DOUBLE_EQ(p.field.goal_width, 2.1);
  EXPECT_DOUBLE_EQ(p.field.penalty_depth, 1.8);
  EXPECT_DOUBLE_EQ(p.field.penalty_width, 6.0);
  EXPECT_DOUBLE_EQ(p.field.centre_circle_radius, 2.0);
  EXPECT_DOUBLE_EQ(p.ball.radius, 0.042);
  EXPECT_DOUBLE_EQ(p.ball.roll_tau, 0.95);
  EXPECT_DOUBLE_EQ(p.ball.stop_speed, 0.02);
  EXPECT_DOUBLE_EQ(p.player.forward_speed, 0.70);
  EXPECT_DOUBLE_EQ(p.skills.kick_reach, 0.44);
  EXPECT_DOUBLE_EQ(p.skills.kick_max_distance, 8);
  EXPECT_DOUBLE_EQ(p.perception.view_cone_deg, 120);
  EXPECT_EQ(p.communication.max_message_chars, 20);
  EXPECT_DOUBLE_EQ(p.referee.goal_pause_seconds, 3);
  EXPECT_DOUBLE_EQ(p.referee.drop_ball_seconds, 15);
  EXPECT_DOUBLE_EQ(p.referee.crowding_opponent_radius, 0.8);
  EXPECT_DOUBLE_EQ(p.referee.crowding_second_radius, 0.4);
  EXPECT_DOUBLE_EQ(p.referee.crowding_third_radius, 1.0);
  EXPECT_DOUBLE_EQ(p.reward.cycle_penalty, 0.01);
  EXPECT_DOUBLE_EQ(p.reward.crowd_radius, 1.5);
  EXPECT_DOUBLE_EQ(p.reward.crowd_penalty, 5);
  EXPECT_DOUBLE_EQ(p.reward.goal_reward, 100);
  const Field f(p.field);
  EXPECT_DOUBLE_EQ(f.half_length, 15);
  EXPECT_DOUBLE_EQ(f.half_goal_width, 1.05);
  EXPECT_TRUE(f.in_own_penalty_area({-13.3, 2.9}));
  EXPECT_FALSE(f.in_own_penalty_area({-13.1, 0}));
  EXPECT_TRUE(f.inside({15.04, 0}, 0.042));   // on the line: still in play
  EXPECT_FALSE(f.inside({15.05, 0}, 0.042));  // the whole ball is over
}

TEST(SimYaml, ShippedFileEqualsTheDefaults) {
  const SimParams loaded = load_sim_params("configs/soccer/sim.yaml");
  EXPECT_EQ(sim_params_yaml(loaded), sim_params_yaml(SimParams{}));
}

TEST(SimYaml, CanonicalDumpReadsBackIdentically) {
  SimParams p;
  p.ball.roll_tau = 0.8125;
  p.perception.mode = PerceptionMode::kFullState;
  p.referee.kickoff_direct_goal_allowed = true;
  const SimParams q = parse_sim_params(sim_params_yaml(p), "dump.yaml");
  EXPECT_EQ(sim_params_yaml(q), sim_params_yaml(p));
  EXPECT_DOUBLE_EQ(q.ball.roll_tau, 0.8125);
  EXPECT_EQ(q.perception.mode, PerceptionMode::kFullState);
}

TEST(SimYaml, UnknownKeyNamesFileLineAndSuggestion) {
  EXPECT_EQ(error_of("ball:\n  radius: 0.05\n  roll_taus: 0.9\n"),
            "test.yaml:3:3: unknown key 'ball.roll_taus' (did you mean 'ball.roll_tau'?)");
  EXPECT_EQ(error_of("bal:\n  radius: 0.05\n"), "test.yaml:1:1: unknown section 'bal' (did you mean 'ball'?)");
  EXPECT_EQ(error_of("weather:\n  rain: 1\n"), "test.yaml:1:1: unknown section 'weather'");
}

TEST(SimYaml, BadValuesNameFileLineAndRange) {
  EXPECT_EQ(error_of("ball:\n  radius: -0.1\n"), "test.yaml:2:11: ball.radius = -0.1: expected a number in [0.001, 1]");
  EXPECT_EQ(error_of("clock:\n  game_cycles: 1.5\n"),
            "test.yaml:2:16: clock.game_cycles = 1.5: expected an integer in [1, 1e+08]");
  EXPECT_EQ(error_of("perception:\n  mode: psychic\n"),
            "test.yaml:2:9: perception.mode = psychic: expected one of realistic, noiseless-cone, full-state");
  EXPECT_EQ(error_of("player:\n  forward_speed: fast\n"),
            "test.yaml:2:18: player.forward_speed = fast: expected a number in [0.01, 10]");
  EXPECT_EQ(error_of("ball: 3\n"), "test.yaml:1:1: 'ball' must be a mapping of parameters");
  EXPECT_EQ(error_of("player:\n  getup_min_seconds: 4\n"),
            "test.yaml: player.getup_min_seconds = 4 must not exceed player.getup_max_seconds = 3");
}

TEST(SimYaml, OverridesAreCheckedToo) {
  SimParams p;
  apply_sim_override(p, "ball.roll_tau=0.5");
  EXPECT_DOUBLE_EQ(p.ball.roll_tau, 0.5);
  try {
    apply_sim_override(p, "ball.rol_tau=0.5");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "override 'ball.rol_tau=0.5': unknown key 'ball.rol_tau' (did you mean 'ball.roll_tau'?)");
  }
  EXPECT_THROW(apply_sim_override(p, "ball.roll_tau"), ConfigError);
  EXPECT_THROW(apply_sim_override(p, "ball.roll_tau=nan"), ConfigError);
}

TEST(MatchYaml, ShippedMatchFilesLoad) {
  const MatchConfig c = load_match_config("configs/soccer/match_5v5.yaml");
  EXPECT_EQ(c.setup.left, "hand_tuned");
  EXPECT_EQ(c.setup.right, "marker");
  EXPECT_EQ(c.setup.team_size, 5);
  EXPECT_EQ(state_variable_count(c.variables), 28);
  EXPECT_EQ(state_variable_count(load_match_config("configs/soccer/match_3v3.yaml").variables), 18);
  EXPECT_EQ(state_variable_count(load_match_config("configs/soccer/match_7v7.yaml").variables), 38);
  EXPECT_EQ(state_variable_count(load_match_config("configs/soccer/match_7v7_30vars.yaml").variables), 30);
}

TEST(MatchYaml, ErrorsNameFileAndLine) {
  auto error = [](const std::string& yaml) {
    try {
      parse_match_config(yaml, "m.yaml", "");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("left: hand_tuned\nrigth: marker\n"),
            "m.yaml:2:1: unknown key 'rigth' (expected one of sim, sim_overrides, left, right, team_size, games, seed, "
            "first_game, state_variables)");
  EXPECT_EQ(error("team_size: 12\n"), "m.yaml:1:12: team_size = 12: expected an integer in [1, 11]");
  EXPECT_NE(error("right: robots\n").find("m.yaml:1:8: right = robots: expected a team preset"), std::string::npos);
  EXPECT_EQ(error("team_size: 3\nstate_variables:\n  n_end: 5\n"),
            "m.yaml: state variables: n_start = 1, n_end = 5, m_max = 3: expected 1 <= n_start <= n_end <= team size (3) "
            "and 0 <= m_max <= team size");
  EXPECT_EQ(error("sim_overrides:\n  ball.radius: 7\n"),
            "m.yaml:2:3: override 'ball.radius=7': ball.radius = 7: expected a number in [0.001, 1]");
}

}  // namespace
}  // namespace horde::soccer
