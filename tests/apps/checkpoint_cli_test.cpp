// `horde run --resume` end to end: a run interrupted by SIGINT (status "interrupted", exit
// 130) or killed outright after a checkpoint, then resumed, ends with the same metrics.csv,
// episodes.csv and summary.json (timings aside) as the same run left alone; resuming a finished run, a folder without a checkpoint, or a
// damaged checkpoint fails with a clear message and leaves the folder as it was.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "tests/apps/cli_helpers.h"

namespace fs = std::filesystem;

namespace {

using horde::testing::config;
using horde::testing::run_horde;
using horde::testing::read;
using horde::testing::Result;

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary | std::ios::trunc) << text; }

// episodes.csv without its last column (the wall time).
std::string untimed_episodes(const std::string& csv) { return std::regex_replace(csv, std::regex(",[^,\n]*\n"), "\n"); }

// summary.json without its timing fields.
std::string untimed(const std::string& summary) {
  return std::regex_replace(summary, std::regex("\"(seconds|steps_per_second)\": [^,\n]*"), "");
}

// Every file of a folder with its bytes.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = read(e.path());
  return files;
}

// Starts `horde run CONFIG ARGS...` in the background, waits until its first checkpoint is on
// disk, sends `signal` and waits for it to end; returns its exit status (-signal if killed).
int run_and_stop(const std::string& config_path, const std::vector<std::string>& args, const fs::path& out,
                 int signal) {
  std::vector<std::string> argv = {"run", config_path, "--quiet", "--out", out.string()};
  argv.insert(argv.end(), args.begin(), args.end());
  const pid_t pid = horde::testing::start_horde(argv);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!fs::exists(out / "checkpoint/state.bin") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  kill(pid, signal);
  int raw = 0;
  waitpid(pid, &raw, 0);
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -WTERMSIG(raw);
}

// A fresh temporary folder per test.
class Resume : public horde::testing::TempFolderTest {
 protected:
  Resume() : TempFolderTest("horde_resume") {}
  fs::path at(const std::string& name) const { return dir_ / name; }
  // Runs CONFIG to the end in folder `name`.
  void run_through(const std::string& config_path, const std::string& args, const std::string& name) {
    const Result r = run_horde("run " + config_path + " " + args + " --quiet --out " + at(name).string());
    ASSERT_EQ(r.status, 0) << r.out;
  }
  // Expects folder b to hold the same results as folder a.
  void expect_same_results(const std::string& a, const std::string& b) {
    EXPECT_EQ(read(at(a) / "metrics.csv"), read(at(b) / "metrics.csv"));
    EXPECT_EQ(untimed_episodes(read(at(a) / "episodes.csv")), untimed_episodes(read(at(b) / "episodes.csv")));
    EXPECT_EQ(untimed_episodes(read(at(a) / "timing.csv")), untimed_episodes(read(at(b) / "timing.csv")));  // the steps
    EXPECT_EQ(untimed(read(at(a) / "summary.json")), untimed(read(at(b) / "summary.json")));
    EXPECT_NE(read(at(b) / "status.json").find("\"status\": \"done\""), std::string::npos) << read(at(b) / "status.json");
  }
  // A 6-game series of configs/soccer/CONFIG (plus overrides) run straight, and killed after its
  // first checkpoint and resumed: the same games, baseline games, metrics and summary.
  void kill_and_resume_series(const std::string& config, const std::vector<std::string>& overrides) {
    const std::string soccer = std::string(HORDE_SOURCE_DIR) + "/configs/soccer/" + config;
    std::vector<std::string> args = {"environment.games=6", "run.checkpoint_every=2", "run.log.interval=1"};
    args.insert(args.end(), overrides.begin(), overrides.end());
    std::string joined;
    for (const auto& a : args) joined += (joined.empty() ? "" : " ") + a;
    run_through(soccer, joined, "straight");
    ASSERT_EQ(run_and_stop(soccer, args, at("killed"), SIGKILL), -SIGKILL);
    ASSERT_NE(read(at("killed") / "status.json").find("\"status\": \"running\""), std::string::npos)
        << "the series ended before it could be killed (a very slow machine?)";
    const Result r = run_horde("run --resume " + at("killed").string() + " --quiet --threads 2");
    ASSERT_EQ(r.status, 0) << r.out;
    EXPECT_NE(r.out.find("series done: learner against marker"), std::string::npos) << r.out;
    for (const char* file : {"games.csv", "baseline.csv"}) EXPECT_EQ(read(at("straight") / file), read(at("killed") / file));
    expect_same_results("straight", "killed");
  }
};

// Mountain Car with its Greedy-GQ controller (ε-greedy: the behaviour's random stream matters),
// a GQ, a TD and a GTD-free horde; 100 episodes take ~30000 steps.
const std::vector<std::string> kCarArgs = {"run.checkpoint_every=4000", "run.log.interval=500"};

TEST_F(Resume, InterruptedRunResumesToTheSameResults) {
  run_through(config("mountain_car.yaml"), "run.checkpoint_every=4000 run.log.interval=500", "straight");
  ASSERT_EQ(run_and_stop(config("mountain_car.yaml"), kCarArgs, at("stopped"), SIGINT), 130);
  const std::string status = read(at("stopped") / "status.json");
  ASSERT_NE(status.find("\"status\": \"interrupted\""), std::string::npos)
      << "the run ended before it could be interrupted (a very slow machine?): " << status;
  EXPECT_NE(status.find("resume with: horde run --resume " + at("stopped").string()), std::string::npos) << status;
  std::smatch m;  // the interrupt wrote its own checkpoint, at the step it stopped
  ASSERT_TRUE(std::regex_search(status, m, std::regex("interrupted \\(SIGINT/SIGTERM\\) at step (\\d+)"))) << status;
  EXPECT_NE(status.find("\"checkpoint_step\": " + m[1].str() + ",\n"), std::string::npos) << status;

  const Result r = run_horde("run --resume " + at("stopped").string() + " --quiet --threads 2");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("run done: "), std::string::npos) << r.out;
  expect_same_results("straight", "stopped");
}

TEST_F(Resume, KilledRunResumesFromItsLastCheckpoint) {
  // SIGKILL: no last checkpoint, status still "running", metrics written past the checkpoint.
  run_through(config("mountain_car.yaml"), "run.checkpoint_every=4000 run.log.interval=500", "straight");
  ASSERT_EQ(run_and_stop(config("mountain_car.yaml"), kCarArgs, at("killed"), SIGKILL), -SIGKILL);
  ASSERT_NE(read(at("killed") / "status.json").find("\"status\": \"running\""), std::string::npos);
  const Result r = run_horde("run --resume " + at("killed").string() + " --quiet");
  ASSERT_EQ(r.status, 0) << r.out;
  expect_same_results("straight", "killed");
}

// A soccer role-learning series checkpoints at game boundaries; killed mid-game, it resumes
// to the same games, baseline games, per-agent metrics and summary as an uninterrupted series.
TEST_F(Resume, KilledSoccerSeriesResumesToTheSameGames) {
  kill_and_resume_series("greedy_gq_3v3.yaml", {});
}

// The same with one set of weights for the team (parameter sharing), on the config with 300
// banked predictions beside the role demon: the shared weights come back with every agent.
TEST_F(Resume, KilledSoccerSeriesWithSharedWeightsResumesToTheSameGames) {
  kill_and_resume_series("horde_3v3.yaml", {"environment.parameter_sharing=true"});
}

// SIGTERM stops a series like SIGINT: after the game being played, status "interrupted", exit
// 130, and --resume takes the folder.
TEST_F(Resume, TerminatedSoccerSeriesExits130AndResumes) {
  const std::string soccer = std::string(HORDE_SOURCE_DIR) + "/configs/soccer/greedy_gq_3v3.yaml";
  const std::vector<std::string> args = {"environment.games=6", "run.checkpoint_every=2", "run.log.interval=1"};
  ASSERT_EQ(run_and_stop(soccer, args, at("stopped"), SIGTERM), 130);
  const std::string status = read(at("stopped") / "status.json");
  ASSERT_NE(status.find("\"status\": \"interrupted\""), std::string::npos)
      << "the series ended before it could be stopped (a very slow machine?): " << status;
  EXPECT_TRUE(std::regex_search(status, std::regex("interrupted \\(SIGINT/SIGTERM\\) after game \\d+; resume with: horde "
                                                   "run --resume ")))
      << status;
  const Result r = run_horde("run --resume " + at("stopped").string() + " --quiet");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("series done: learner against marker"), std::string::npos) << r.out;
}

TEST_F(Resume, LuaConfigResumesFromTheRecordedFiles) {
  // A Lua config's config.yaml cannot be read back: the resumed run reloads the recorded Lua
  // file and overrides and checks that they still resolve to config.yaml. A run that crashed
  // after its checkpoint at step 1400 (a finished 1400-step run with status "running") goes on
  // to 2000 steps, its length extended: the same results as 2000 steps straight.
  run_through(config("nexting.lua"), "run.steps=2000 run.checkpoint_every=700 run.log.interval=300", "straight");
  EXPECT_NE(read(at("straight") / "status.json").find("\"checkpoint_step\": 2000"), std::string::npos)
      << "a finished run keeps its final state";
  run_through(config("nexting.lua"), "run.steps=1400 run.checkpoint_every=700 run.log.interval=300", "crashed");
  write(at("crashed") / "status.json", "{\"status\": \"running\", \"reason\": \"\", \"steps\": 1400}\n");
  write(at("crashed") / "summary.json", "");
  const Result r = run_horde("run --resume " + at("crashed").string() + " run.steps=2000 --quiet");
  ASSERT_EQ(r.status, 0) << r.out;
  expect_same_results("straight", "crashed");
  EXPECT_EQ(read(at("crashed") / "overrides.txt"),
            "run.steps=1400\nrun.checkpoint_every=700\nrun.log.interval=300\nrun.steps=2000\n");
}

TEST_F(Resume, RecordingAndReplayResume) {
  // A run that records its experience continues the recording; a replay continues from its
  // file position. Both as if they had crashed after their last checkpoint.
  run_through(config("mountain_car.yaml"), "run.episodes=10 run.record.trajectory=true run.checkpoint_every=1000",
              "online");
  fs::copy(at("online"), at("online_crashed"), fs::copy_options::recursive);
  write(at("online_crashed") / "status.json", "{\"status\": \"running\"}\n");
  Result r = run_horde("run --resume " + at("online_crashed").string() + " --quiet");
  ASSERT_EQ(r.status, 0) << r.out;
  expect_same_results("online", "online_crashed");
  EXPECT_EQ(read(at("online") / "experience.hxp"), read(at("online_crashed") / "experience.hxp"));

  write(at("replay.yaml"), "include: [" + config("mountain_car.yaml") + "]\n" +
                               "environment: {type: replay, file: " + (at("online") / "experience.hxp").string() +
                               "}\nrun: {episodes: 10, steps: 0, checkpoint_every: 700}\n");
  run_through(at("replay.yaml").string(), "~environment.step_limit", "offline");
  fs::copy(at("offline"), at("offline_crashed"), fs::copy_options::recursive);
  write(at("offline_crashed") / "status.json", "{\"status\": \"running\"}\n");
  r = run_horde("run --resume " + at("offline_crashed").string() + " --quiet");
  ASSERT_EQ(r.status, 0) << r.out;
  expect_same_results("offline", "offline_crashed");
}

TEST_F(Resume, BadResumesFailClearlyAndTouchNothing) {
  run_through(config("random_walk.yaml"), "run.steps=3000 run.checkpoint_every=1000", "done");
  {  // a finished run
    const auto before = snapshot(at("done"));
    const Result r = run_horde("run --resume " + at("done").string() + " --quiet");
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.out.find(at("done").string() + ": the run is done; there is nothing to resume"), std::string::npos)
        << r.out;
    EXPECT_EQ(snapshot(at("done")), before);
  }
  // The same run as if it had crashed at step 2500, with a damaged checkpoint.
  fs::copy(at("done"), at("truncated"), fs::copy_options::recursive);
  write(at("truncated") / "status.json", "{\"status\": \"running\", \"reason\": \"\", \"steps\": 2500}\n");
  const fs::path file = at("truncated") / "checkpoint/state.bin";
  const std::string bytes = read(file);
  write(file, bytes.substr(0, 100));
  {
    const auto before = snapshot(at("truncated"));
    const Result r = run_horde("run --resume " + at("truncated").string() + " --quiet");
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.out.find(file.string() + ": truncated at byte 100 (the header says " + std::to_string(bytes.size()) +
                         " bytes)"),
              std::string::npos)
        << r.out;
    EXPECT_EQ(snapshot(at("truncated")), before);
  }
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x10;
  write(file, flipped);
  {
    const auto before = snapshot(at("truncated"));
    const Result r = run_horde("run --resume " + at("truncated").string() + " --quiet");
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.out.find(file.string() + ": checksum mismatch: the checkpoint is corrupted"), std::string::npos) << r.out;
    EXPECT_EQ(snapshot(at("truncated")), before);
  }
  fs::remove_all(at("truncated") / "checkpoint");
  {
    const Result r = run_horde("run --resume " + at("truncated").string() + " --quiet");
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.out.find(at("truncated").string() + ": no checkpoint to resume from"), std::string::npos) << r.out;
  }
  {
    const Result r = run_horde("run --resume " + at("nowhere").string() + " --quiet");
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.out.find(at("nowhere").string() + ": no such run folder to resume"), std::string::npos) << r.out;
  }
}

TEST_F(Resume, ResumeTakesNoConfigAndNoOverrides) {
  Result r = run_horde("run --resume " + at("x").string() + " run.seed=10");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("run --resume DIR: the run continues with the config recorded in DIR; the only overrides "
                       "allowed make it longer (run.steps=N, run.episodes=N, environment.games=N), got 'run.seed=10'"),
            std::string::npos)
      << r.out;
  r = run_horde("run " + config("random_walk.yaml") + " --resume " + at("x").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("run --resume DIR: expected no CONFIG"), std::string::npos) << r.out;
  r = run_horde("run " + config("random_walk.yaml") + " run.checkpoint_every=-1 --quiet --out " + at("bad").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("run.checkpoint_every"), std::string::npos) << r.out;
}

}  // namespace
