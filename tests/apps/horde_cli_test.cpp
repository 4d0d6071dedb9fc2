// The `horde` program end to end: shipped configs run and learn, run folders hold their
// records (episodes.csv, timing.csv), bad input exits 2 with FILE:LINE:COL messages and makes
// no run folder, diff exits as diff(1), --version and COMMAND --help, a recorded run replays
// bit-identically, and results do not depend on --threads.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "tests/apps/cli_helpers.h"

namespace fs = std::filesystem;

namespace {

using horde::testing::config;
using horde::testing::run_horde;
using horde::testing::read;
using horde::testing::Result;

// A fresh temporary folder per test.
class HordeCli : public horde::testing::TempFolderTest {
 protected:
  HordeCli() : TempFolderTest("horde_cli") {}
  std::string at(const std::string& name) const { return (dir_ / name).string(); }
};

// The "demons" array of summary.json (everything but timings).
std::string demons_of(const std::string& summary) { return summary.substr(summary.find("\"demons\"")); }

double number_after(const std::string& text, const std::string& key) {
  const auto at = text.find("\"" + key + "\": ");
  EXPECT_NE(at, std::string::npos) << key;
  return std::stod(text.substr(at + key.size() + 4));
}

TEST_F(HordeCli, RunWritesACompleteRecord) {
  const Result r = run_horde("run " + config("random_walk.yaml") + " --quiet --out " + at("run"));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("results: " + at("run")), std::string::npos) << r.out;
  for (const char* f : {"config.yaml", "overrides.txt", "meta.json", "metrics.csv", "timing.csv", "episodes.csv",
                        "summary.json", "status.json"})
    EXPECT_TRUE(fs::exists(dir_ / "run" / f)) << f;
  EXPECT_NE(read(dir_ / "run/status.json").find("\"status\": \"done\""), std::string::npos);
  const std::string meta = read(dir_ / "run/meta.json");
  for (const char* key : {"git_commit", "git_dirty", "seed", "host", "compiler", "build_type", "config_hash"})
    EXPECT_NE(meta.find(std::string("\"") + key + "\""), std::string::npos) << key;
  const std::string metrics = read(dir_ / "run/metrics.csv");
  EXPECT_EQ(metrics.rfind("step,demon,metric,value\n", 0), 0u);
  EXPECT_NE(metrics.find("\n20000,v_target,prediction,"), std::string::npos);
  // Wall time goes to timing.csv, one row per log interval (10000 steps), so metrics.csv stays comparable.
  const std::string timing = read(dir_ / "run/timing.csv");
  EXPECT_TRUE(std::regex_search(timing, std::regex("^step,wall_time\n10000,[0-9]+\\.[0-9]{3}\n20000,"))) << timing;
  EXPECT_TRUE(std::regex_search(timing, std::regex("\n320000,[0-9]+\\.[0-9]{3}\n$"))) << timing;
}

TEST_F(HordeCli, RunFoldersGoBelowRunRecordFolder) {
  const Result r = run_horde("run " + config("random_walk.yaml") + " run.steps=100 run.record.folder=" + at("mine") +
                             " --quiet");
  ASSERT_EQ(r.status, 0) << r.out;
  ASSERT_TRUE(fs::is_directory(dir_ / "mine/random_walk")) << r.out;
  const auto run = fs::directory_iterator(dir_ / "mine/random_walk")->path();
  EXPECT_NE(r.out.find("results: " + run.string()), std::string::npos) << r.out;
  EXPECT_NE(read(run / "status.json").find("\"status\": \"done\""), std::string::npos);
}

TEST_F(HordeCli, EpisodesCsvHoldsEachEpisodeAndTheSummaryItsMeans) {
  const Result r = run_horde("run " + config("mountain_car.yaml") + " run.episodes=20 --quiet --out " + at("run"));
  ASSERT_EQ(r.status, 0) << r.out;
  std::istringstream lines(read(dir_ / "run/episodes.csv"));
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "episode,end_step,length,return_drive,wall_time");  // one return per control demon
  const std::regex row("(\\d+),(\\d+),(\\d+),(-?\\d+),(\\d+\\.\\d{3})");
  long episode = 0, end = 0, last_lengths = 0;
  while (std::getline(lines, line)) {
    std::smatch m;
    ASSERT_TRUE(std::regex_match(line, m, row)) << line;
    EXPECT_EQ(std::stol(m[1]), ++episode);
    EXPECT_EQ(std::stol(m[2]), end += std::stol(m[3]));  // episodes follow each other
    EXPECT_EQ(std::stol(m[4]), -std::stol(m[3]));        // Mountain Car pays -1 per step
    if (episode > 18) last_lengths += std::stol(m[3]);
  }
  EXPECT_EQ(episode, 20);
  const std::string summary = read(dir_ / "run/summary.json");
  EXPECT_EQ(number_after(summary, "steps"), end);
  EXPECT_EQ(number_after(summary, "mean_return_last_tenth"), -last_lengths / 2.0) << summary;  // the last 2 of 20
  EXPECT_EQ(number_after(summary, "mean_episode_steps_last_tenth"), last_lengths / 2.0) << summary;
  EXPECT_NE(r.out.find("mean return of drive, last 2 episodes: " + std::to_string(-last_lengths / 2)), std::string::npos)
      << r.out;
}

TEST_F(HordeCli, ExistingRunFolderIsNeverOverwritten) {
  fs::create_directories(dir_ / "taken");
  std::ofstream(dir_ / "taken/keep.txt") << "precious";
  const Result r = run_horde("run " + config("random_walk.yaml") + " --quiet --out " + at("taken"));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("refusing to overwrite"), std::string::npos) << r.out;
  EXPECT_EQ(read(dir_ / "taken/keep.txt"), "precious");
}

TEST_F(HordeCli, BadConfigExitsTwoAndMakesNoRunFolder) {
  std::ofstream(at("bad.yaml")) << "environment: {type: random_walk}\n"
                                   "features: {t: {type: one_hot, signal: state, size: 9}}\n"
                                   "policies: {b: {type: uniform}}\n"
                                   "demons:\n"
                                   "  - name: d\n"
                                   "    learner: {type: td, alpha: -1}\n"
                                   "    question: {target: b, gamma: 1.5, r: rewrd}\n"
                                   "    answer: {behaviour: b, features: t, lamda: 0.5}\n";
  const Result r = run_horde("run " + at("bad.yaml") + " --quiet --out " + at("run"));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(at("bad.yaml") + ":6:"), std::string::npos) << r.out;  // alpha, with its line
  EXPECT_NE(r.out.find(":7:"), std::string::npos) << r.out;                     // gamma and r
  EXPECT_NE(r.out.find("did you mean 'lambda'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("did you mean 'reward'"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "run")) << r.out;
  // So a retry with the config fixed may use the same --out.
  const Result retry = run_horde("run " + config("random_walk.yaml") + " run.steps=100 --quiet --out " + at("run"));
  EXPECT_EQ(retry.status, 0) << retry.out;
}

TEST_F(HordeCli, DemonNamesThatWouldBreakCsvAreLocatedErrors) {
  std::ofstream(at("comma.yaml")) << "include: [" << config("random_walk.yaml") << "]\n"
                                  << "demons:\n  - name: 'v,target'\n";
  const Result r = run_horde("check " + at("comma.yaml"));
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(at("comma.yaml") + ":3:11: error: demons[3].name: demon name 'v,target' must not contain a "
                       "comma, a double quote or a line break (it would break the CSV records)"),
            std::string::npos)
      << r.out;
}

TEST_F(HordeCli, BadCommandLinesExitTwo) {
  EXPECT_EQ(run_horde("frobnicate").status, 2);
  EXPECT_EQ(run_horde("run").status, 2);
  const Result threads = run_horde("run " + config("random_walk.yaml") + " --threads zero");
  EXPECT_EQ(threads.status, 2);
  EXPECT_NE(threads.out.find("--threads: expected an integer >= 1, got 'zero'"), std::string::npos) << threads.out;
  const Result missing = run_horde("check " + at("nowhere.yaml"));
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.out.find("nowhere.yaml"), std::string::npos) << missing.out;
}

TEST_F(HordeCli, PrintConfigRoundTripsAndDiffShowsOverrides) {
  const Result printed = run_horde("print-config " + config("mountain_car.yaml"));
  ASSERT_EQ(printed.status, 0) << printed.out;
  std::ofstream(at("printed.yaml")) << printed.out;
  const Result again = run_horde("print-config " + at("printed.yaml"));
  ASSERT_EQ(again.status, 0) << again.out;
  EXPECT_EQ(again.out, printed.out);
  const Result provenance = run_horde("print-config " + config("mountain_car.yaml") + " run.seed=7 --provenance");
  EXPECT_NE(provenance.out.find("seed: 7  # override #1 `run.seed=7`"), std::string::npos) << provenance.out;
  const Result diff = run_horde("diff " + config("mountain_car.yaml") + " " + at("printed.yaml"));
  EXPECT_EQ(diff.status, 0);
  EXPECT_EQ(diff.out, "no differences\n");
  std::ofstream(at("other.yaml")) << "include: [" << config("mountain_car.yaml") << "]\nrun: {seed: 2}\n";
  const Result changed = run_horde("diff " + config("mountain_car.yaml") + " " + at("other.yaml"));
  EXPECT_EQ(changed.status, 1);  // as diff(1)
  EXPECT_NE(changed.out.find("~ run.seed: 1 -> 2"), std::string::npos) << changed.out;
  const Result bad = run_horde("diff " + config("mountain_car.yaml") + " " + at("nowhere.yaml"));
  EXPECT_EQ(bad.status, 2) << bad.out;
}

TEST_F(HordeCli, DiffReadsRunFolders) {
  const std::string steps = " run.steps=10 --quiet --out ";
  ASSERT_EQ(run_horde("run " + config("random_walk.yaml") + steps + at("a")).status, 0);
  ASSERT_EQ(run_horde("run " + config("random_walk.yaml") + " run.seed=3" + steps + at("b")).status, 0);
  const Result same = run_horde("diff " + at("a") + " " + config("random_walk.yaml") + " run.steps=10");
  EXPECT_EQ(same.status, 0) << same.out;
  EXPECT_EQ(same.out, "no differences\n");
  const Result changed = run_horde("diff " + at("a") + " " + at("b"));
  EXPECT_EQ(changed.status, 1) << changed.out;
  EXPECT_NE(changed.out.find("~ run.seed: 1 -> 3"), std::string::npos) << changed.out;
  fs::create_directories(dir_ / "empty");
  const Result empty = run_horde("diff " + at("a") + " " + at("empty"));
  EXPECT_EQ(empty.status, 2);
  EXPECT_EQ(empty.out, "horde: error: " + at("empty") + ": a folder without config.yaml is not a run folder\n");
}

// Overrides apply to both sides of a diff, or to one with --side: what an override changes.
TEST_F(HordeCli, DiffAppliesOverridesToOneSideWhenAsked) {
  const std::string c = config("random_walk.yaml");
  const Result both = run_horde("diff " + c + " " + c + " run.seed=5");
  EXPECT_EQ(both.status, 0) << both.out;
  const Result b = run_horde("diff " + c + " " + c + " run.seed=5 --side b");
  EXPECT_EQ(b.status, 1) << b.out;
  EXPECT_EQ(b.out, "~ run.seed: 1 -> 5\n");
  const Result a = run_horde("diff " + c + " " + c + " run.seed=5 --side a");
  EXPECT_EQ(a.status, 1) << a.out;
  EXPECT_EQ(a.out, "~ run.seed: 5 -> 1\n");
  const Result bad = run_horde("diff " + c + " " + c + " --side left");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find("--side: expected a, b or both"), std::string::npos) << bad.out;
  const Result elsewhere = run_horde("check " + c + " --side b");
  EXPECT_EQ(elsewhere.status, 2);
  EXPECT_NE(elsewhere.out.find("--side goes with diff"), std::string::npos) << elsewhere.out;
}

TEST_F(HordeCli, VersionAndCommandHelp) {
  const Result version = run_horde("--version");
  EXPECT_EQ(version.status, 0);
  EXPECT_TRUE(std::regex_match(version.out, std::regex("horde 0\\.1 \\(git ([0-9a-f]+|unknown)[^\n]*\\)\n"))) << version.out;
  const Result diff = run_horde("diff --help");
  EXPECT_EQ(diff.status, 0);
  EXPECT_EQ(diff.out.rfind("usage:\n  diff A B [overrides]", 0), 0u) << diff.out;
  EXPECT_EQ(diff.out.find("  run "), std::string::npos) << diff.out;  // that command's lines only
  const Result run = run_horde("run --threads zero --help");  // --help wins over the rest of the line
  EXPECT_EQ(run.status, 0);
  EXPECT_NE(run.out.find("  run --resume DIR"), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("  sweep "), std::string::npos) << run.out;
  EXPECT_EQ(run_horde("help list").out.rfind("usage:\n  list [SECTION]                   registered learners, policies, "
                                               "functions, feature maps, environments,\n", 0),
            0u);
  const Result all = run_horde("--help");
  EXPECT_NE(all.out.find("  sweep SWEEP.yaml"), std::string::npos) << all.out;
  EXPECT_NE(all.out.find("  run CONFIG"), std::string::npos) << all.out;
}

TEST_F(HordeCli, ListShowsEveryRegistry) {
  const Result r = run_horde("list");
  ASSERT_EQ(r.status, 0);
  for (const char* name : {"greedy_gq", "off_pac", "emphatic_td", "perturbed_gibbs", "tile_coder", "timescale",
                           "mountain_car", "replay"})
    EXPECT_NE(r.out.find(std::string("  ") + name + ":"), std::string::npos) << name;
}

TEST_F(HordeCli, GreedyGqLearnsMountainCar) {
  const Result r = run_horde("run " + config("mountain_car.yaml") + " --quiet --out " + at("run"));
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string summary = read(dir_ / "run/summary.json");
  // A uniformly random policy needs thousands of steps (it mostly hits the 2000-step limit).
  EXPECT_LT(number_after(summary, "mean_episode_steps_last_tenth"), 400) << summary;
}

TEST_F(HordeCli, NextingHordeOfFiveHundredDemons) {
  const Result one = run_horde("run " + config("nexting.lua") + " run.steps=3000 --quiet --threads 1 --out " + at("one"));
  ASSERT_EQ(one.status, 0) << one.out;
  EXPECT_NE(one.out.find("520 demons"), std::string::npos) << one.out;
  const Result two = run_horde("run " + config("nexting.lua") + " run.steps=3000 --quiet --threads 2 --out " + at("two"));
  ASSERT_EQ(two.status, 0) << two.out;
  EXPECT_EQ(demons_of(read(dir_ / "one/summary.json")), demons_of(read(dir_ / "two/summary.json")));
  EXPECT_TRUE(fs::exists(dir_ / "one/lua/nexting.lua"));  // the Lua config is kept with the run
}

TEST_F(HordeCli, RecordedExperienceReplaysBitIdentically) {
  const Result online = run_horde("run " + config("mountain_car.yaml") +
                              " run.episodes=20 run.record.trajectory=true run.log.interval=1 --quiet --out " + at("online"));
  ASSERT_EQ(online.status, 0) << online.out;
  ASSERT_TRUE(fs::exists(dir_ / "online/experience.hxp"));
  // The same demons, learning offline from the recording, recording it again. The recording
  // ends at an episode's end: its last step is learned, logged and recorded like the others.
  std::ofstream(at("replay.yaml")) << "include: [" << config("mountain_car.yaml") << "]\n"
                                   << "environment: {type: replay, file: " << at("online/experience.hxp") << "}\n"
                                   << "run: {episodes: 20, steps: 0, log: {interval: 1}, record: {trajectory: true}}\n";
  const Result offline = run_horde("run " + at("replay.yaml") + " ~environment.step_limit --quiet --out " + at("offline"));
  ASSERT_EQ(offline.status, 0) << offline.out;
  EXPECT_EQ(demons_of(read(dir_ / "online/summary.json")), demons_of(read(dir_ / "offline/summary.json")));
  EXPECT_EQ(read(dir_ / "online/metrics.csv"), read(dir_ / "offline/metrics.csv"));
  EXPECT_EQ(read(dir_ / "online/experience.hxp"), read(dir_ / "offline/experience.hxp"));
  // Asked for more episodes than were recorded, the replay ends with the recording, every step logged.
  const Result longer = run_horde("run " + at("replay.yaml") + " ~environment.step_limit run.episodes=30 --quiet --out " +
                                  at("longer"));
  ASSERT_EQ(longer.status, 0) << longer.out;
  EXPECT_EQ(read(dir_ / "online/metrics.csv"), read(dir_ / "longer/metrics.csv"));
}

// A soccer_roles config is a run like any other: its folder keeps the games, the baseline on
// the same game seeds, the resolved simulator parameters and each agent's demons.
TEST_F(HordeCli, SoccerSeriesKeepsGamesBaselineAndAgentMetrics) {
  const std::string soccer = std::string(HORDE_SOURCE_DIR) + "/configs/soccer/";
  const Result r = run_horde("run " + soccer + "greedy_gq_3v3.yaml environment.games=3 environment.sim.ball.roll_tau=0.9"
                             " run.log.interval=1 --quiet --out " + at("series"));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("learner:  W/D/L [0-9]+/[0-9]+/[0-9]+  goal difference"))) << r.out;
  EXPECT_NE(r.out.find("hand_tuned on the same game seeds: W/D/L"), std::string::npos) << r.out;
  const std::string games = read(dir_ / "series/games.csv");
  EXPECT_EQ(games.rfind("game,opponent,goals_for,goals_against,goal_difference,result,cycles,striker_changes,decisions\n0,marker,", 0), 0u)
      << games;
  EXPECT_EQ(std::count(games.begin(), games.end(), '\n'), 4);
  EXPECT_EQ(std::count(games.begin(), games.end(), '\n'), 4);
  const std::string baseline = read(dir_ / "series/baseline.csv");
  EXPECT_EQ(std::count(baseline.begin(), baseline.end(), '\n'), 4) << baseline;
  const std::string metrics = read(dir_ / "series/metrics.csv");
  EXPECT_NE(metrics.find(",agent1.roles,prediction,"), std::string::npos);
  EXPECT_NE(metrics.find(",agent2.roles,td_error,"), std::string::npos);
  EXPECT_NE(read(dir_ / "series/sim.yaml").find("roll_tau: 0.9"), std::string::npos);
  const std::string summary = read(dir_ / "series/summary.json");
  EXPECT_EQ(number_after(summary, "learning_agents"), 2);
  EXPECT_NE(summary.find("\"baseline_team\": \"hand_tuned\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"bins\""), std::string::npos);
}

// The flagship: 300 predictive demons beside each agent's role demon, RUPEE logged, and the
// summary and the console say how many of them have been learned.
TEST_F(HordeCli, FlagshipSeriesReportsLearnedPredictions) {
  const std::string soccer = std::string(HORDE_SOURCE_DIR) + "/configs/soccer/horde_3v3.yaml";
  const Result r = run_horde("run " + soccer + " environment.games=2 run.checkpoint_every=0 --quiet --out " + at("flagship"));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex("learned \\(RUPEE below a quarter of its peak\\): agent1 [0-9]+ of 301, "
                                                  "agent2 [0-9]+ of 301 demons"))) << r.out;
  const std::string summary = read(dir_ / "flagship/summary.json");
  EXPECT_EQ(number_after(summary, "demons_per_agent"), 301);
  EXPECT_NE(summary.find("\"name\": \"goal_for@0.95|BM\""), std::string::npos);
  EXPECT_NE(summary.find("\"peak_rupee\""), std::string::npos);
  EXPECT_NE(read(dir_ / "flagship/metrics.csv").find(",agent2.crowded@0.5|FL,rupee,"), std::string::npos);
}

// Offline (paper §6): each learning agent's experience, recorded during a series, relearned
// by the replay environment with the same demons gives that agent's predictions bit for bit.
TEST_F(HordeCli, SoccerExperienceRelearnedOfflineIsBitIdentical) {
  const std::string soccer = std::string(HORDE_SOURCE_DIR) + "/configs/soccer/greedy_gq_3v3.yaml";
  const Result online = run_horde("run " + soccer + " environment.games=2 run.record.trajectory=true --quiet --out " + at("online"));
  ASSERT_EQ(online.status, 0) << online.out;
  const std::string summary = read(dir_ / "online/summary.json");
  for (int slot : {1, 2}) {
    const std::string file = at("online") + "/experience_agent" + std::to_string(slot) + ".hxp";
    const std::string out = at("offline" + std::to_string(slot));
    const Result offline = run_horde("run " + soccer + " '~environment' '+environment={type: replay, file: " + file +
                                     "}' --quiet --out " + out);
    ASSERT_EQ(offline.status, 0) << offline.out;
    // The agent's entry in the series summary: its role demon's last prediction, δ and UDE.
    const std::size_t agent = summary.find("\"slot\": " + std::to_string(slot));
    ASSERT_NE(agent, std::string::npos) << summary;
    const std::string replayed = read(fs::path(out) / "summary.json");
    for (const char* key : {"prediction", "td_error", "ude"})
      EXPECT_EQ(number_after(summary.substr(agent), key), number_after(replayed.substr(replayed.find("\"demons\"")), key))
          << "agent " << slot << ", " << key;
    EXPECT_EQ(number_after(summary.substr(agent), "decisions"), number_after(replayed, "steps"));
  }
}

// horde evaluate: the learned roles of a finished series, frozen, on held-out games beside the
// baseline on the same seeds; a folder without weights or that is no series is refused.
TEST_F(HordeCli, EvaluateFreezesTheLearnedRolesOnHeldOutGames) {
  const std::string soccer = std::string(HORDE_SOURCE_DIR) + "/configs/soccer/greedy_gq_3v3.yaml";
  ASSERT_EQ(run_horde("run " + soccer + " environment.games=2 run.checkpoint_every=5 --quiet --out " + at("trained")).status, 0);
  const Result r = run_horde("evaluate " + at("trained") + " --games 2 --first-game 500");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("games 500..501"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("advantage per game: "), std::string::npos) << r.out;
  const std::string games = read(dir_ / "trained/evaluation/games.csv");
  EXPECT_NE(games.find("\n500,marker,"), std::string::npos) << games;
  EXPECT_NE(games.find("\n501,marker,"), std::string::npos) << games;
  EXPECT_NE(read(dir_ / "trained/evaluation/summary.json").find("\"ci95_low\""), std::string::npos);
  const Result again = run_horde("evaluate " + at("trained") + " --games 2 --first-game 500 --out " + at("again"));
  ASSERT_EQ(again.status, 0) << again.out;
  EXPECT_EQ(read(dir_ / "again/games.csv"), games);  // deterministic
  // --policy: the greedy target plays what the ε-greedy behaviour finds most likely; a policy
  // the series does not have is refused with the names it has.
  const Result greedy = run_horde("evaluate " + at("trained") + " --games 2 --first-game 500 --policy greedy --out " + at("greedy"));
  ASSERT_EQ(greedy.status, 0) << greedy.out;
  EXPECT_NE(greedy.out.find("(frozen, policy greedy)"), std::string::npos) << greedy.out;
  EXPECT_NE(r.out.find("(frozen, policy behaviour)"), std::string::npos) << r.out;
  EXPECT_EQ(read(dir_ / "greedy/games.csv"), games);
  const Result unknown = run_horde("evaluate " + at("trained") + " --games 1 --policy greedyy --out " + at("unknown"));
  EXPECT_EQ(unknown.status, 2) << unknown.out;
  EXPECT_NE(unknown.out.find("evaluate: --policy greedyy: the series has no such policy (known: 'greedy', 'behaviour')"),
            std::string::npos) << unknown.out;
  EXPECT_EQ(run_horde("check " + soccer + " --policy greedy").status, 2);  // an evaluate flag only

  ASSERT_EQ(run_horde("run " + soccer + " environment.games=1 run.checkpoint_every=0 --quiet --out " + at("no_weights")).status, 0);
  const Result none = run_horde("evaluate " + at("no_weights"));
  EXPECT_EQ(none.status, 1) << none.out;
  EXPECT_NE(none.out.find("no learned weights to evaluate"), std::string::npos) << none.out;
  const Result usage = run_horde("evaluate " + at("trained") + " environment.games=3");
  EXPECT_EQ(usage.status, 2) << usage.out;
}

// Learning from the hand-tuned assignment (configs/experiments/demonstration_5v5.yaml): the
// behaviour reads the environment's hand_tuned_role signal, and evaluate --policy greedy plays
// the learned values, not the behaviour (which would replay the hand-tuned roles).
TEST_F(HordeCli, ADemonstrationSeriesIsEvaluatedByItsGreedyPolicy) {
  const std::string demo = std::string(HORDE_SOURCE_DIR) + "/configs/experiments/demonstration_5v5.yaml";
  ASSERT_EQ(run_horde("run " + demo + " environment.games=1 run.checkpoint_every=1 --quiet --out " + at("demo")).status, 0);
  const Result greedy = run_horde("evaluate " + at("demo") + " --games 1 --policy greedy --out " + at("greedy"));
  ASSERT_EQ(greedy.status, 0) << greedy.out;
  EXPECT_NE(greedy.out.find("(frozen, policy greedy)"), std::string::npos) << greedy.out;
  EXPECT_NE(read(dir_ / "greedy/summary.json").find("\"policy\": \"greedy\""), std::string::npos);
}

// The advice table (configs/experiments/advice_table_5v5.yaml): its `advice` policy plays the
// hand-tuned advice through the learner's interface, whatever the table learned (the same games
// after 1 and after 2 training games), and `greedy` plays the table.
TEST_F(HordeCli, AnAdviceTableSeriesEvaluatesTheAdviceAndTheTable) {
  const std::string table = std::string(HORDE_SOURCE_DIR) + "/configs/experiments/advice_table_5v5.yaml";
  for (const char* games : {"1", "2"})
    ASSERT_EQ(run_horde("run " + table + " environment.games=" + games + " --quiet --out " + at(std::string("t") + games)).status, 0);
  for (const char* run : {"t1", "t2"}) {
    const Result advice = run_horde("evaluate " + at(run) + " --games 2 --policy advice --out " + at(std::string(run) + "/advice"));
    ASSERT_EQ(advice.status, 0) << advice.out;
    EXPECT_NE(advice.out.find("(frozen, policy advice)"), std::string::npos) << advice.out;
  }
  EXPECT_EQ(read(dir_ / "t1/advice/games.csv"), read(dir_ / "t2/advice/games.csv"));
  const Result greedy = run_horde("evaluate " + at("t2") + " --games 1 --policy greedy --out " + at("t2/greedy"));
  ASSERT_EQ(greedy.status, 0) << greedy.out;
  EXPECT_NE(read(dir_ / "t2/greedy/summary.json").find("\"policy\": \"greedy\""), std::string::npos);
}

// Learning curves as PNG: run.plot draws a series' curve into its folder; horde plot redraws
// it, overlays folders, and plots a metric of any run; a folder that is no run is an error.
TEST_F(HordeCli, PlotsAreWrittenAsPng) {
  const std::string soccer = std::string(HORDE_SOURCE_DIR) + "/configs/soccer/greedy_gq_3v3.yaml";
  const Result r = run_horde("run " + soccer + " environment.games=2 run.plot=true run.bin_games=1 --quiet --out " + at("a"));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("plot: " + at("a") + "/learning_curve.png"), std::string::npos) << r.out;
  const std::string png = "\x89PNG";
  EXPECT_EQ(read(dir_ / "a/learning_curve.png").substr(0, 4), png);
  ASSERT_EQ(run_horde("run " + config("random_walk.yaml") + " --quiet --out " + at("walk")).status, 0);
  const Result overlay = run_horde("plot " + at("a") + " " + at("a") + " --out " + at("both.png"));
  EXPECT_EQ(overlay.status, 0) << overlay.out;
  EXPECT_EQ(read(dir_ / "both.png").substr(0, 4), png);
  const Result metric = run_horde("plot " + at("walk") + " --metric prediction");
  EXPECT_EQ(metric.status, 0) << metric.out;
  EXPECT_EQ(read(dir_ / "walk/learning_curve.png").substr(0, 4), png);
  const Result missing = run_horde("plot " + at("nothing"));
  EXPECT_EQ(missing.status, 1) << missing.out;
  EXPECT_NE(missing.out.find(at("nothing") + ": no such run folder"), std::string::npos) << missing.out;
  const Result no_rows = run_horde("plot " + at("walk") + " --metric rupee");
  EXPECT_NE(no_rows.out.find("no 'rupee' rows"), std::string::npos) << no_rows.out;
}

// Baselines are configs of the same language with no demons; a fixed strategy with demons, or
// a learning team without them, is refused before anything runs.
TEST_F(HordeCli, SoccerBaselinesAndTheirErrors) {
  const std::string soccer = std::string(HORDE_SOURCE_DIR) + "/configs/soccer/";
  const Result fixed = run_horde("run " + soccer + "scram_3v3.yaml environment.games=2 --quiet --out " + at("scram"));
  ASSERT_EQ(fixed.status, 0) << fixed.out;
  EXPECT_NE(fixed.out.find("scram:  W/D/L"), std::string::npos) << fixed.out;
  EXPECT_FALSE(fs::exists(dir_ / "scram/metrics.csv"));
  const Result with_demons =
      run_horde("run " + soccer + "greedy_gq_3v3.yaml environment.team=hand_tuned --quiet --out " + at("bad1"));
  EXPECT_EQ(with_demons.status, 2) << with_demons.out;
  EXPECT_NE(with_demons.out.find("'hand_tuned' is a fixed strategy and plays without demons"), std::string::npos)
      << with_demons.out;
  const Result no_demons = run_horde("check " + soccer + "hand_tuned_3v3.yaml environment.team=learner");
  EXPECT_EQ(no_demons.status, 2) << no_demons.out;
  EXPECT_NE(no_demons.out.find("demons: no demons declared"), std::string::npos) << no_demons.out;
}

}  // namespace

// A Lua policy's size is known only when it runs: the run stops at its first call, before any
// step, with the function's location, a failed status and exit 1.
TEST_F(HordeCli, LuaPolicyWithTheWrongNumberOfActionsFailsTheRun) {
  const Result r = run_horde("run " + config("baird.yaml") +
                         " '~policies.behaviour' '+policies.behaviour={lua: \"function(s) return {0.2, 0.3, 0.5} end\"}'"
                         " --quiet --out " + at("run"));
  EXPECT_EQ(r.status, 1) << r.out;
  const std::string status = read(dir_ / "run/status.json");
  EXPECT_NE(status.find("\"status\": \"failed\""), std::string::npos) << status;
  EXPECT_NE(status.find("Lua function at override #2"), std::string::npos) << status;
  EXPECT_NE(status.find("returned 3 probabilities, expected 2 (one per action)"), std::string::npos) << status;
  EXPECT_NE(read(dir_ / "run/summary.json").find("\"steps\": 0"), std::string::npos);
}

// RUPEE is opt-in (two weight-sized vectors per demon): logged when run.log.metrics lists it,
// refused at check time, with the key's location, when it would not fit in memory.
TEST_F(HordeCli, RupeeIsLoggedWhenAskedForAndRefusedWhenTooLarge) {
  const Result r = run_horde("run " + config("random_walk.yaml") +
                         " run.steps=20000 '+run.log.metrics=[prediction, rupee]' --quiet --out " + at("run"));
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string metrics = read(dir_ / "run/metrics.csv");
  EXPECT_NE(metrics.find("\n10000,v_target,rupee,"), std::string::npos);
  const double early = std::stod(metrics.substr(metrics.find("\n10000,v_target,rupee,") + 22));
  const double late = std::stod(metrics.substr(metrics.find("\n20000,v_target,rupee,") + 22));
  EXPECT_GT(early, 0);
  EXPECT_LT(late, early);  // learning progress slows as GTD(λ) converges
  EXPECT_NE(read(dir_ / "run/summary.json").find("\"rupee\": "), std::string::npos);

  const Result big = run_horde("check " + config("mountain_car.yaml") +
                           " features.tiles.memory=268435456 '+run.log.metrics=[prediction, rupee]'");
  EXPECT_EQ(big.status, 2) << big.out;
  EXPECT_NE(big.out.find("error: run.log.metrics: rupee for 4 demons needs 16384 MiB (two vectors of the weight size "
                         "per demon), more than 4096 MiB"),
            std::string::npos)
      << big.out;
}
