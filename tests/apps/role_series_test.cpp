// The soccer role-learning series (soccer/role_series.h) on the shipped configs, loaded as
// `horde run` loads them: the time steps each agent's Horde is handed follow the paper's
// episode rules (goals terminal for exactly the open intervals, becoming striker a
// pseudo-termination, the game's end a cut), weights persist across games, results do not
// depend on the thread count, a checkpoint continues bit-identically, a short series beats
// the weakest opponent, and bad soccer configs get located errors. With parameter sharing
// the agents read one set of weights, whatever the thread count and through a checkpoint.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "apps/horde/load_horde.h"
#include "core/horde/state_archive.h"
#include "soccer/role_series.h"
#include "tests/apps/cli_helpers.h"

namespace horde {
namespace {

using soccer::AgentSignal;
using soccer::GameRecord;
using soccer::RoleSeries;
using soccer::SoccerRolesEnvironment;

std::string soccer_config(const std::string& name) { return std::string(HORDE_SOURCE_DIR) + "/configs/soccer/" + name; }

// A shipped soccer config compiled as `horde run` compiles it.
struct SoccerConfig {
  LoadedHorde loaded;
  explicit SoccerConfig(const std::string& name, const std::vector<std::string>& overrides = {})
      : loaded(load_horde(soccer_config(name), overrides, true)) {
    if (!loaded.ok()) throw std::runtime_error(loaded.config.diagnostics.report());
  }
  const SoccerRolesEnvironment& env() const {
    return dynamic_cast<const SoccerRolesEnvironment&>(*loaded.compiled.environment);
  }
  const HordeModel& model() const { return *loaded.compiled.model; }
  std::unique_ptr<RoleSeries> series(std::size_t threads = 1) const {
    return std::make_unique<RoleSeries>(env(), model(), loaded.compiled.run.seed, threads);
  }
};

double signal(const TimeStep& ts, const SoccerRolesEnvironment& env, AgentSignal s) {
  return ts.observation[env.state_variables() + static_cast<std::size_t>(s)];
}

bool same_games(const GameRecord& a, const GameRecord& b) {
  return a.game == b.game && a.opponent == b.opponent && a.goals_for == b.goals_for &&
         a.goals_against == b.goals_against && a.cycles == b.cycles && a.striker_changes == b.striker_changes &&
         a.decisions == b.decisions;
}

// Every agent's predictions and a spread of its role demon's weights, bit for bit.
void expect_same_learning(const RoleSeries& a, const RoleSeries& b) {
  ASSERT_EQ(a.agents(), b.agents());
  for (std::size_t k = 0; k < a.agents(); ++k) {
    ASSERT_EQ(a.horde(k).steps(), b.horde(k).steps()) << "agent " << k;
    for (Index d = 0; d < a.horde(k).model().demons().size(); ++d) {
      ASSERT_EQ(a.horde(k).report(d).prediction, b.horde(k).report(d).prediction) << "agent " << k << " demon " << d;
      ASSERT_EQ(a.horde(k).report(d).delta, b.horde(k).report(d).delta);
    }
    for (std::size_t i = 0; i < 1000000; i += 997) ASSERT_EQ(a.horde(k).weight(0, i), b.horde(k).weight(0, i)) << i;
  }
}

TEST(RoleSeries, TimeStepsFollowTheEpisodeRules) {
  const SoccerConfig c("greedy_gq_5v5.yaml");
  const SoccerRolesEnvironment& env = c.env();
  auto series = c.series();
  struct Seen {
    std::uint64_t point;
    std::size_t agent;
    TimeStep step;
    std::vector<double> signals;
  };
  std::vector<Seen> seen;
  series->set_observer([&](std::uint64_t point, std::size_t agent, const TimeStep& ts) {
    seen.push_back({point, agent, ts, {ts.observation.begin(), ts.observation.end()}});
  });
  int goals = 0, strikers = 0, cuts = 0;
  for (std::uint64_t game = 0; game < 2; ++game) {
    seen.clear();
    const GameRecord record = series->play(game);
    std::vector<bool> open(series->agents(), false);
    std::map<std::uint64_t, std::vector<const Seen*>> by_point;
    for (const Seen& s : seen) by_point[s.point].push_back(&s);
    int goals_for = 0, goals_against = 0;
    const std::uint64_t last_point = seen.back().point;
    for (const auto& [point, steps] : by_point) {
      bool goal = false, scored = false;
      for (const Seen* s : steps) {
        TimeStep ts = s->step;
        ts.observation = s->signals;
        const bool for_us = signal(ts, env, AgentSignal::goal_for) == 1;
        const bool against = signal(ts, env, AgentSignal::goal_against) == 1;
        const bool striker = signal(ts, env, AgentSignal::became_striker) == 1;
        EXPECT_EQ(signal(ts, env, AgentSignal::game), static_cast<double>(game));
        EXPECT_EQ(signal(ts, env, AgentSignal::slot), static_cast<double>(series->slot(s->agent)));
        if (ts.first()) {
          EXPECT_FALSE(open[s->agent]) << "a first step while a decision is open, point " << point;
          EXPECT_EQ(signal(ts, env, AgentSignal::cycles), 0);
          open[s->agent] = true;
          continue;
        }
        ASSERT_TRUE(open[s->agent]) << "a step with no open decision, point " << point;
        if (for_us || against) {  // a goal: terminal, z from the goal signals
          EXPECT_TRUE(ts.last() && ts.discount == 0);
          goal = true;
          scored = for_us;
        } else if (striker) {  // pseudo-termination: the trace is cut
          EXPECT_TRUE(ts.last() && ts.discount == 0);
          ++strikers;
        } else if (ts.last()) {  // the game's end: a cut, bootstrapping kept
          EXPECT_EQ(ts.discount, 1);
          EXPECT_EQ(point, last_point);
          ++cuts;
        } else {
          EXPECT_GT(signal(ts, env, AgentSignal::cycles), 0);
        }
        if (ts.last()) open[s->agent] = false;
      }
      if (goal) {
        // The goal closed every interval open before it (z reaches exactly those agents), all
        // with the same outcome, and nobody takes a role at the goal itself.
        for (const Seen* s : steps) {
          std::vector<double> o = s->signals;
          EXPECT_EQ(o[env.state_variables() + static_cast<std::size_t>(scored ? AgentSignal::goal_for : AgentSignal::goal_against)], 1);
          EXPECT_FALSE(s->step.first());
        }
        for (std::size_t k = 0; k < open.size(); ++k)
          EXPECT_FALSE(open[k]) << "agent " << k << " still open after a goal at point " << point;
        ++(scored ? goals_for : goals_against);
        ++goals;
      }
    }
    for (std::size_t k = 0; k < open.size(); ++k) EXPECT_FALSE(open[k]) << "agent " << k << " open after the game";
    // A goal is seen when some interval was open (nearly always: it closes them).
    EXPECT_LE(goals_for, record.goals_for);
    EXPECT_LE(goals_against, record.goals_against);
  }
  EXPECT_GT(goals, 0);     // the rules above were exercised
  EXPECT_GT(strikers, 0);
  EXPECT_GT(cuts, 0);
}

// Weights persist across the games of a series: the second game of a series is not the
// second game played by agents that start from zero weights.
TEST(RoleSeries, WeightsPersistAcrossGames) {
  const SoccerConfig c("greedy_gq_3v3.yaml");
  auto series = c.series(), fresh = c.series();
  series->play(0);
  const Real after_one = series->horde(0).report(0).prediction;
  EXPECT_NE(after_one, 0);
  const std::uint64_t steps_one = series->horde(0).steps();
  series->play(1);
  fresh->play(1);
  EXPECT_GT(series->horde(0).steps(), steps_one);  // the same Horde learned on
  EXPECT_NE(series->horde(0).report(0).prediction, fresh->horde(0).report(0).prediction);
  double differing = 0;
  for (std::size_t i = 0; i < 1000008; i += 7) differing += series->horde(0).weight(0, i) != fresh->horde(0).weight(0, i);
  EXPECT_GT(differing, 100);
}

// Evaluation: the learned policy frozen. Playing held-out games changes no weight and no
// counter, and the same game played twice gives the same result (no random draw).
TEST(RoleSeries, FrozenPlayLearnsNothing) {
  const SoccerConfig c("greedy_gq_3v3.yaml");
  auto series = c.series(), copy = c.series();
  series->play(0);
  copy->play(0);
  const GameRecord a = series->play_frozen(1000000);
  const GameRecord b = series->play_frozen(1000000);
  EXPECT_TRUE(same_games(a, b));
  EXPECT_GT(a.decisions, 100);
  expect_same_learning(*series, *copy);  // nothing moved
}

TEST(RoleSeries, ResultsDoNotDependOnTheThreadCount) {
  const SoccerConfig c("horde_5v5.yaml");  // 4 agents, each a role demon and 300 predictions
  auto one = c.series(1), two = c.series(2);
  for (std::uint64_t g = 0; g < 2; ++g) EXPECT_TRUE(same_games(one->play(g), two->play(g)));
  expect_same_learning(*one, *two);
}

class RoleSeriesFiles : public testing::TempFolderTest {
 protected:
  RoleSeriesFiles() : TempFolderTest("role_series") {}
};

// A checkpoint at a game boundary, loaded into a new series, continues exactly as the
// uninterrupted series does (the games are seeded by index).
void expect_checkpoint_continues(const SoccerConfig& c, const std::filesystem::path& dir) {
  auto whole = c.series();
  std::vector<GameRecord> games;
  for (std::uint64_t g = 0; g < 3; ++g) games.push_back(whole->play(g));
  auto first = c.series();
  EXPECT_TRUE(same_games(first->play(0), games[0]));
  const auto file = dir / "state.bin";
  {
    StateWriter out(file, 42);
    first->save(out);
    out.commit();
  }
  auto resumed = c.series(2);
  StateReader in(file, 42);
  resumed->load(in);
  in.finish();
  EXPECT_TRUE(same_games(resumed->play(1), games[1]));
  EXPECT_TRUE(same_games(resumed->play(2), games[2]));
  expect_same_learning(*whole, *resumed);
}

TEST_F(RoleSeriesFiles, ACheckpointContinuesBitIdentically) {
  expect_checkpoint_continues(SoccerConfig("greedy_gq_3v3.yaml"), dir_);
}

// ---- parameter sharing (environment.parameter_sharing: true) ----

const std::vector<std::string> kSharing = {"environment.parameter_sharing=true"};

// After a game every agent reads the same weights (one set, updated by all), which are not
// the weights any independent learner ends with; each agent still has its own trace and
// decisions.
TEST(RoleSeriesSharing, EveryAgentReadsTheSameWeights) {
  const SoccerConfig shared("horde_5v5.yaml", kSharing), independent("horde_5v5.yaml");
  auto s = shared.series(), i = independent.series();
  s->play(0);
  i->play(0);
  ASSERT_EQ(s->agents(), 4u);
  const Index role = 0, prediction = 1;  // the role demon (solo Greedy-GQ) and a banked GTD demon
  ASSERT_EQ(shared.model().demons()[role].bank, kNone);
  ASSERT_NE(shared.model().demons()[prediction].bank, kNone);
  EXPECT_FALSE(s->horde(0).shares_weights());  // the owner
  EXPECT_GT(s->horde(0).bank(0).resident_bytes(), 0u);
  std::size_t nonzero = 0, differing = 0;
  for (std::size_t k = 1; k < s->agents(); ++k) {
    EXPECT_TRUE(s->horde(k).shares_weights());
    EXPECT_GT(s->horde(k).steps(), 50u);
    EXPECT_EQ(s->horde(k).bank(0).resident_bytes(), 0u);  // its bank's rows are agent 1's
    for (std::size_t w = 0; w < 1000008; w += 13) {
      ASSERT_EQ(s->horde(k).weight(role, w), s->horde(0).weight(role, w)) << "agent " << k << " weight " << w;
      nonzero += s->horde(0).weight(role, w) != 0;
      differing += s->horde(0).weight(role, w) != i->horde(0).weight(role, w);
    }
    for (std::size_t w = 0; w < 100; ++w)
      ASSERT_EQ(s->horde(k).weight(prediction, w), s->horde(0).weight(prediction, w)) << "agent " << k;
  }
  EXPECT_GT(nonzero, 100u);
  EXPECT_GT(differing, 100u);
  // The agents learned from their own decisions: their last reports differ.
  EXPECT_NE(s->horde(0).report(role).prediction, s->horde(1).report(role).prediction);
}

// With one shared set of weights the team learning from scratch still beats the ball-chasing
// swarm: +0.67 goals a game over 60 games at seed 1 (+0.60 over the first 30). The standard
// error of a 60-game mean is about 0.24 (sd 1.86 a game against the swarm), so more than 0.4
// is a win by over 1.6 standard errors. (Seeds 1-4 gave +0.67 to +1.18 with sharing, +0.43 to
// +1.07 for the independent learners: docs/ABLATIONS.md.)
TEST(RoleSeriesSharing, AShortSeriesBeatsTheWeakestOpponent) {
  const SoccerConfig c("greedy_gq_3v3.yaml", {"environment.opponents=swarm", kSharing[0]});
  auto series = c.series();
  double sum = 0;
  for (std::uint64_t g = 0; g < 60; ++g) sum += series->play(g).difference();
  EXPECT_GT(sum / 60, 0.4);
}

TEST(RoleSeriesSharing, ResultsDoNotDependOnTheThreadCount) {
  const SoccerConfig c("horde_5v5.yaml", kSharing);
  auto one = c.series(1), two = c.series(2);
  EXPECT_TRUE(same_games(one->play(0), two->play(0)));
  expect_same_learning(*one, *two);
}

TEST_F(RoleSeriesFiles, ACheckpointWithSharedWeightsContinuesBitIdentically) {
  expect_checkpoint_continues(SoccerConfig("greedy_gq_3v3.yaml", kSharing), dir_);
}

// A known outcome: two agents learning from scratch for 30 games beat the ball-chasing swarm,
// the weakest scripted team, by more than a goal a game (the standard error is about 0.25).
TEST(RoleSeries, AShortSeriesBeatsTheWeakestOpponent) {
  const SoccerConfig c("greedy_gq_3v3.yaml", {"environment.opponents=swarm"});
  auto series = c.series();
  double sum = 0;
  for (std::uint64_t g = 0; g < 30; ++g) sum += series->play(g).difference();
  EXPECT_GT(sum / 30, 0.8);
}

// The per-agent signals are usable by name in any function slot: the paper's reward written in
// Lua from the environment's pieces learns exactly what the native weighted sum learns.
TEST(RoleSeries, LuaReadsThePerAgentSignals) {
  const SoccerConfig native("greedy_gq_3v3.yaml");
  const SoccerConfig lua("greedy_gq_3v3.yaml",
                         {"signals.paper_reward={lua: \"function(s) return s.ball_dx - 0.01 * s.cycles - 5 * s.crowded end\"}",
                          "signals.goal_outcome={lua: \"function(s) return 100 * s.goal_for - 100 * s.goal_against end\"}"});
  auto a = native.series(), b = lua.series();
  EXPECT_TRUE(same_games(a->play(0), b->play(0)));
  expect_same_learning(*a, *b);
}

// Every shipped soccer config compiles; each learning one plays a game.
TEST(RoleSeries, ShippedConfigsCompileAndPlay) {
  for (const char* kind : {"greedy_gq", "off_pac", "hand_tuned", "scram", "static"})
    for (int n : {3, 5, 7}) {
      const std::string name = std::string(kind) + "_" + std::to_string(n) + "v" + std::to_string(n) + ".yaml";
      const SoccerConfig c(name);
      EXPECT_EQ(c.env().config().team_size, n) << name;
      EXPECT_EQ(c.env().config().learning(), c.loaded.compiled.model != nullptr) << name;
      if (c.env().config().learning() && n == 3) {
        const GameRecord g = c.series()->play(0);
        EXPECT_GT(g.decisions, 100) << name;
      }
    }
  for (const char* name : {"horde_3v3.yaml", "horde_5v5.yaml"}) {
    const SoccerConfig c(name);
    EXPECT_EQ(c.model().demons().size(), 301u) << name;
  }
}

// environment.decide_on_striker_exit reaches the game: the series takes the decisions of the
// strikers' exits as well (more decisions, more time steps), and the default keeps the paper's
// interface (the same game as a config without the key).
TEST(RoleSeries, DecideOnStrikerExitAddsTheExitDecisions) {
  const SoccerConfig paper("greedy_gq_3v3.yaml");
  const SoccerConfig off("greedy_gq_3v3.yaml", {"environment.decide_on_striker_exit=false"});
  const SoccerConfig on("greedy_gq_3v3.yaml", {"environment.decide_on_striker_exit=true"});
  EXPECT_FALSE(paper.env().config().decide_on_striker_exit);
  EXPECT_TRUE(on.env().config().decide_on_striker_exit);
  const GameRecord a = paper.series()->play(0), b = off.series()->play(0), c = on.series()->play(0);
  EXPECT_TRUE(same_games(a, b));
  EXPECT_GT(c.decisions, a.decisions + 10) << a.decisions;
}

// Bad soccer configs: a located error naming the key and what was expected.
TEST(RoleSeries, BadSoccerConfigsGetLocatedErrors) {
  auto errors = [](const std::vector<std::string>& overrides) {
    LoadedHorde l = load_horde(soccer_config("greedy_gq_3v3.yaml"), overrides, true);
    return l.ok() ? std::string() : l.config.diagnostics.report();
  };
  EXPECT_NE(errors({"environment.opponents=markr"}).find("did you mean 'marker'"), std::string::npos)
      << errors({"environment.opponents=markr"});
  EXPECT_NE(errors({"environment.team_size=0"}).find("environment.team_size=0`: error: environment.team_size: 0 is out of range"),
            std::string::npos)
      << errors({"environment.team_size=0"});
  EXPECT_NE(errors({"environment.team_size=12"}).find("environment.team_size: 12 is out of range: expected an integer in [1, 11]"),
            std::string::npos)
      << errors({"environment.team_size=12"});
  EXPECT_NE(errors({"environment.state_variables.n_end=4"}).find("n_end"), std::string::npos)
      << errors({"environment.state_variables.n_end=4"});
  const std::string missing = errors({"features.roles.signals=[hb, a9b]"});
  EXPECT_NE(missing.find("a9b"), std::string::npos) << missing;
  EXPECT_NE(errors({"environment.sim.ball.roll_tua=0.8"}).find("environment.sim.ball.roll_tua: no such key to set"),
            std::string::npos)
      << errors({"environment.sim.ball.roll_tua=0.8"});
  EXPECT_NE(errors({"environment.sim.ball.roll_tua=0.8"}).find("did you mean 'roll_tau'?"), std::string::npos)
      << errors({"environment.sim.ball.roll_tua=0.8"});
  EXPECT_EQ(errors({"environment.sim.ball.roll_tau=0.8", "environment.team_size=5"}), "");
  const std::string sharing = errors({"environment.parameter_sharing=maybe"});
  EXPECT_NE(sharing.find("environment.parameter_sharing=maybe`: error: environment.parameter_sharing"), std::string::npos)
      << sharing;
  EXPECT_NE(errors({"environment.parameter_shareing=true"}).find("did you mean 'parameter_sharing'?"), std::string::npos)
      << errors({"environment.parameter_shareing=true"});
}

}  // namespace
}  // namespace horde
