// The offline check of a soccer series (issue 18): every agent's recorded experience relearned by
// the replay environment (scripts/offline_relearn.sh) gives the independent learners' weights bit
// for bit, so the offline policy (horde evaluate --agents-from) plays exactly the online one's
// held-out games; --agents-from refuses, with exit status 2 and the folder named, what is not a
// finished replay run of the series' model (or stopped before the end of the agent's experience),
// a folder count other than the learning agents', and a series whose agents share their weights.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/apps/cli_helpers.h"

namespace fs = std::filesystem;

namespace {

using horde::testing::read;
using horde::testing::Result;
using horde::testing::run_horde;
using horde::testing::run_shell;

class OfflineRelearn : public horde::testing::TempFolderTest {
 protected:
  OfflineRelearn() : TempFolderTest("offline_relearn") {}
  std::string at(const std::string& name) const { return (dir_ / name).string(); }
  // A 2-game 3v3 series (Greedy-GQ; or `config`) recording each agent's experience, into `name`.
  void series(const std::string& name, const std::string& overrides = "",
              const std::string& config = "greedy_gq_3v3.yaml") const {
    const Result r = run_horde("run " + std::string(HORDE_SOURCE_DIR) + "/configs/soccer/" + config +
                               " environment.games=2 run.record.trajectory=true " + overrides + " --quiet --out " + at(name));
    ASSERT_EQ(r.status, 0) << r.out;
  }
  // Agent `slot`'s experience of `series` relearned offline into `name`, with `overrides`.
  void replay(const std::string& series, int slot, const std::string& name, const std::string& overrides) const {
    const Result r = run_horde("run " + at(series) + "/config.yaml '~environment' '+environment={type: replay, file: " +
                               at(series) + "/experience_agent" + std::to_string(slot) + ".hxp}' " + overrides +
                               " --quiet --out " + at(name));
    ASSERT_EQ(r.status, 0) << r.out;
  }
  // horde evaluate SERIES --agents-from FOLDERS (names in the test's folder), expected to be refused.
  void expect_refused(const std::string& folders, const std::string& message) const {
    std::string list;
    for (std::size_t from = 0; from <= folders.size();) {
      const std::size_t comma = std::min(folders.find(',', from), folders.size());
      if (!list.empty()) list += ',';
      list += at(folders.substr(from, comma - from));
      from = comma + 1;
    }
    const Result r = run_horde("evaluate " + at("series") + " --games 1 --agents-from " + list + " --out " + at("x"));
    EXPECT_EQ(r.status, 2) << folders << ": " << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << folders << ": " << r.out;
    EXPECT_FALSE(fs::exists(dir_ / "x")) << "nothing is played or written";
  }

  const std::string soccer_ = std::string(HORDE_SOURCE_DIR) + "/configs/soccer/greedy_gq_3v3.yaml";
  const std::string script_ = "HORDE=" + std::string(HORDE_BINARY) + " bash " + HORDE_SOURCE_DIR + "/scripts/offline_relearn.sh ";
};

TEST_F(OfflineRelearn, OfflinePolicyPlaysExactlyTheOnlineGames) {
  series("series");
  const Result r = run_shell(script_ + at("series") + " --games 2 --first-game 700");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("games identical: true; offline weights bit-identical to the online ones: 2 of 2 agents"),
            std::string::npos) << r.out;
  const fs::path offline = dir_ / "series/offline";
  for (const char* agent : {"agent1", "agent2"})
    EXPECT_NE(read(offline / agent / "status.json").find("\"status\": \"done\""), std::string::npos) << agent;
  const std::string online_games = read(offline / "evaluation_online/games.csv");
  EXPECT_NE(online_games.find("\n701,marker,"), std::string::npos) << online_games;
  EXPECT_EQ(read(offline / "evaluation_offline/games.csv"), online_games);
  const std::string summary = read(offline / "summary.json");
  EXPECT_NE(summary.find("\"games_identical\": true"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"agents_with_weights_equal_online\": 2"), std::string::npos) << summary;
  const auto side = [&](const std::string& name) {
    const auto from = summary.find("\"" + name + "\": {");
    return summary.substr(summary.find('{', from), summary.find('}', from) - summary.find('{', from));
  };
  EXPECT_NE(side("online").find("\"games\": 2, \"wins\": "), std::string::npos) << summary;
  EXPECT_EQ(side("online"), side("offline"));
  EXPECT_NE(read(offline / "evaluation_offline/summary.json").find("\"weights_equal_online\": true"), std::string::npos);

  // With 300 predictive demons beside the role demon, RUPEE monitored: the same (the series'
  // agents are built with their monitors, as their checkpoints hold them).
  series("horde", "environment.games=1", "horde_3v3.yaml");
  const Result horde = run_shell(script_ + at("horde") + " --games 1");
  ASSERT_EQ(horde.status, 0) << horde.out;
  EXPECT_NE(horde.out.find("games identical: true; offline weights bit-identical to the online ones: 2 of 2 agents"),
            std::string::npos) << horde.out;

  // Once is enough: the offline folder is not overwritten.
  const Result again = run_shell(script_ + at("series") + " --games 1");
  EXPECT_EQ(again.status, 2) << again.out;
  EXPECT_NE(again.out.find("offline exists; remove it to check again"), std::string::npos) << again.out;
}

TEST_F(OfflineRelearn, AgentsFromRefusesWhatIsNotTheSeriesOfflineRun) {
  series("series");
  replay("series", 1, "agent1", "run.checkpoint_every=1000000000");
  replay("series", 2, "agent2", "run.checkpoint_every=1000000000");
  replay("series", 1, "no_checkpoint", "run.checkpoint_every=0");
  replay("series", 1, "other_model", "run.checkpoint_every=1000000000 demons.roles.learner.alpha=0.02");
  replay("series", 1, "cut_short", "run.checkpoint_every=1000000000 run.steps=100");
  fs::copy(dir_ / "agent1", dir_ / "interrupted", fs::copy_options::recursive);
  {
    std::string status = read(dir_ / "interrupted/status.json");
    status.replace(status.find("\"done\""), 6, "\"interrupted\"");
    std::ofstream(dir_ / "interrupted/status.json") << status;
  }
  fs::copy(dir_ / "agent1", dir_ / "edited", fs::copy_options::recursive);
  std::ofstream(dir_ / "edited/config.yaml", std::ios::app) << "# edited after the run\n";
  expect_refused("agent1", "1 folder for the 2 learning agents of " + at("series"));
  expect_refused("agent1,agent2,agent1", "3 folders for the 2 learning agents");
  expect_refused("series,agent2", at("series") + ": not an offline replay run (its environment is 'soccer_roles'");
  expect_refused("agent1,missing", at("missing") + ": no such run folder");
  expect_refused("interrupted,agent2", at("interrupted") + ": not a finished replay run (status interrupted)");
  expect_refused("no_checkpoint,agent2", at("no_checkpoint") + ": its final state was not checkpointed (no checkpoint");
  expect_refused("cut_short,agent2", at("cut_short") + ": its replay of " + at("series") +
                                        "/experience_agent1.hxp stopped after 100 of the agent's ");
  expect_refused("edited,agent2", at("edited") + ": its checkpoint does not load into agent 1: ");
  expect_refused("agent1,other_model", at("other_model") + ": its model differs from the series' (");
  expect_refused("agent1,other_model", "in its demons section, 'alpha: 0.02' where the series has 'alpha: 0.01'");

  // The right folders in the wrong order load (the same model), but are not the online agents.
  const Result swapped = run_horde("evaluate " + at("series") + " --games 1 --agents-from " + at("agent2") + "," +
                                   at("agent1") + " --out " + at("swapped"));
  ASSERT_EQ(swapped.status, 0) << swapped.out;
  EXPECT_NE(swapped.out.find("agent1 from " + at("agent2") + " (offline, replayed " + at("series") +
                             "/experience_agent2.hxp): weights differ from the series' checkpoint"),
            std::string::npos) << swapped.out;

  // Shared weights have no offline counterpart; the flag belongs to evaluate.
  series("shared", "environment.parameter_sharing=true");
  const Result shared =
      run_horde("evaluate " + at("shared") + " --agents-from " + at("agent1") + "," + at("agent2") + " --out " + at("x"));
  EXPECT_EQ(shared.status, 2) << shared.out;
  EXPECT_NE(shared.out.find(at("shared") + " shares one set of weights among its agents"), std::string::npos) << shared.out;
  const Result script = run_shell(script_ + at("shared"));
  EXPECT_EQ(script.status, 2) << script.out;
  EXPECT_NE(script.out.find("its agents share one set of weights"), std::string::npos) << script.out;
  EXPECT_FALSE(fs::exists(dir_ / "shared/offline"));
  const Result flag = run_horde("run " + soccer_ + " --agents-from " + at("agent1"));
  EXPECT_EQ(flag.status, 2) << flag.out;
  EXPECT_NE(flag.out.find("--agents-from goes with evaluate"), std::string::npos) << flag.out;
}

}  // namespace
