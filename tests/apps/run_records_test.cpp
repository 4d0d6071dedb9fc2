// The records a run folder can be trusted with, end to end through the `horde` binary:
// meta.json, status.json and summary.json are JSON a library reads back (with the start and
// end, command line, version, CPU and OS; the writer's pid, host and heartbeat); console.log
// keeps what the run printed; a finished run extended with a larger length ends as the longer
// run straight; a write that fails (a file grown past what the disk allows, simulated with
// RLIMIT_FSIZE) fails the run loudly and leaves no half-written record behind; a run killed
// outright is recognisable ("killed") and its resume says what it drops.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <thread>

#include "tests/apps/cli_helpers.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using horde::testing::config;
using horde::testing::read;
using horde::testing::Result;
using horde::testing::run_horde;
using horde::testing::start_horde;

// `horde ARGS` with its files limited to `kib` KiB each (writes past it fail with EFBIG, as
// on a full disk; SIGXFSZ ignored so that the write fails instead of killing the program).
Result run_horde_with_file_limit(const std::string& args, int kib) {
  const std::string command = "bash -c \"trap '' XFSZ; ulimit -f " + std::to_string(kib) + "; exec " +
                              std::string(HORDE_BINARY) + " " + args + "\" 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  const int raw = pclose(pipe);
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, out};
}

json read_json(const fs::path& file) { return json::parse(read(file)); }

// Every file below `dir` whose name ends in .tmp.
std::vector<std::string> temp_files(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().extension() == ".tmp") out.push_back(e.path().string());
  return out;
}

// summary.json without its timing fields.
std::string untimed(const std::string& summary) {
  return std::regex_replace(summary, std::regex("\"(seconds|steps_per_second)\": [^,\n]*"), "");
}

// episodes.csv without its last column (the wall time).
std::string untimed_rows(const std::string& csv) { return std::regex_replace(csv, std::regex(",[^,\n]*\n"), "\n"); }

class RunRecords : public horde::testing::TempFolderTest {
 protected:
  RunRecords() : TempFolderTest("horde_records") {}
  fs::path at(const std::string& name) const { return dir_ / name; }
};

TEST_F(RunRecords, MetaStatusAndConsoleAreRecorded) {
  const Result r = run_horde("run " + config("random_walk.yaml") + " run.steps=500 --quiet --out " + at("a").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const json meta = read_json(at("a") / "meta.json");
  EXPECT_NE(meta.at("command_line").get<std::string>().find("run " + config("random_walk.yaml") + " run.steps=500"),
            std::string::npos);
  EXPECT_FALSE(meta.at("version").get<std::string>().empty());
  EXPECT_FALSE(meta.at("cpu").get<std::string>().empty());
  EXPECT_NE(meta.at("os").get<std::string>().find("Linux"), std::string::npos) << meta.dump();
  const std::regex iso("\\d{4}-\\d\\d-\\d\\dT\\d\\d:\\d\\d:\\d\\dZ");
  EXPECT_TRUE(std::regex_match(meta.at("start_time").get<std::string>(), iso)) << meta.dump();
  EXPECT_TRUE(std::regex_match(meta.at("end_time").get<std::string>(), iso)) << meta.dump();
  EXPECT_EQ(meta.at("end_status"), "done");

  const json status = read_json(at("a") / "status.json");
  EXPECT_EQ(status.at("status"), "done");
  EXPECT_EQ(status.at("steps"), 500);
  EXPECT_GT(status.at("pid").get<int>(), 0);
  EXPECT_FALSE(status.at("host").get<std::string>().empty());
  EXPECT_TRUE(std::regex_match(status.at("updated").get<std::string>(), iso)) << status.dump();

  EXPECT_EQ(read_json(at("a") / "summary.json").at("steps"), 500);
  const std::string console = read(at("a") / "console.log");
  EXPECT_NE(console.find("run done: 500 steps"), std::string::npos) << console;
  EXPECT_NE(console.find("results: " + at("a").string()), std::string::npos) << console;
}

TEST_F(RunRecords, FinishedRunExtendedEndsAsTheLongerRunStraight) {
  const std::string base = "run " + config("random_walk.yaml") + " run.checkpoint_every=1000 run.log.interval=700 --quiet";
  ASSERT_EQ(run_horde(base + " run.steps=6000 --out " + at("straight").string()).status, 0);
  ASSERT_EQ(run_horde(base + " run.steps=3000 --out " + at("extended").string()).status, 0);
  Result r = run_horde("run --resume " + at("extended").string() + " run.steps=6000 --quiet");
  ASSERT_EQ(r.status, 0) << r.out;
  // 3000 is not a multiple of the log interval: the finished run's last row goes, as the longer run has none there.
  EXPECT_NE(r.out.find("resume: dropping what was written after the checkpoint at step 3000 (metrics.csv"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(read(at("straight") / "metrics.csv"), read(at("extended") / "metrics.csv"));
  EXPECT_EQ(untimed_rows(read(at("straight") / "episodes.csv")), untimed_rows(read(at("extended") / "episodes.csv")));
  EXPECT_EQ(untimed(read(at("straight") / "summary.json")), untimed(read(at("extended") / "summary.json")));
  EXPECT_NE(read(at("extended") / "config.yaml").find("steps: 6000"), std::string::npos);

  r = run_horde("run --resume " + at("extended").string() + " run.steps=6000 --quiet");  // not longer
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find(at("extended").string() + ": the run is done after 6000 steps and "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("to extend it, give a larger run.steps or run.episodes"), std::string::npos) << r.out;
  r = run_horde("run --resume " + at("extended").string() + " --quiet");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("the run is done; there is nothing to resume (to go on longer, resume it with a larger "
                       "run.steps"),
            std::string::npos)
      << r.out;
}

TEST_F(RunRecords, FinishedSeriesExtendedEndsAsTheLongerSeriesStraight) {
  const std::string soccer = std::string(HORDE_SOURCE_DIR) + "/configs/soccer/greedy_gq_3v3.yaml";
  const std::string base = "run " + soccer + " run.checkpoint_every=2 run.log.interval=2 run.compare_with=hand_tuned --quiet";
  ASSERT_EQ(run_horde(base + " environment.games=5 --out " + at("straight").string()).status, 0);
  ASSERT_EQ(run_horde(base + " environment.games=3 --out " + at("extended").string()).status, 0);
  const Result r = run_horde("run --resume " + at("extended").string() + " environment.games=5 --quiet");
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* file : {"games.csv", "baseline.csv", "metrics.csv"})
    EXPECT_EQ(read(at("straight") / file), read(at("extended") / file)) << file;
  EXPECT_EQ(untimed(read(at("straight") / "summary.json")), untimed(read(at("extended") / "summary.json")));
}

TEST_F(RunRecords, FullDiskFailsTheRunWithoutTornRecords) {
  // metrics.csv reaches the limit mid-run: the run fails (exit 1, status "failed" naming the
  // file and the reason), and summary.json, status.json and meta.json are still whole JSON.
  const Result r = run_horde_with_file_limit(
      "run " + config("random_walk.yaml") + " run.steps=200000 run.log.interval=10 --quiet --out " + at("full").string(),
      64);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_EQ(r.out.find("run done"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("run failed: "), std::string::npos) << r.out;
  const json status = read_json(at("full") / "status.json");
  EXPECT_EQ(status.at("status"), "failed");
  EXPECT_EQ(status.at("reason"), (at("full") / "metrics.csv").string() + ": cannot write: File too large");
  EXPECT_EQ(read_json(at("full") / "summary.json").at("status"), "failed");
  EXPECT_EQ(read_json(at("full") / "meta.json").at("end_status"), "failed");
  EXPECT_TRUE(temp_files(at("full")).empty());
}

TEST_F(RunRecords, CheckpointThatCannotBeWrittenFailsTheRun) {
  const Result r = run_horde_with_file_limit("run " + config("mountain_car.yaml") +
                                                 " run.steps=3000 run.checkpoint_every=1000 --quiet --out " +
                                                 at("ckpt").string(),
                                             64);
  EXPECT_EQ(r.status, 1) << r.out;
  const json status = read_json(at("ckpt") / "status.json");
  EXPECT_EQ(status.at("status"), "failed");
  EXPECT_NE(status.at("reason").get<std::string>().find("state.bin: write failed"), std::string::npos) << status.dump();
  EXPECT_FALSE(fs::exists(at("ckpt") / "checkpoint" / "state.bin"));
  EXPECT_TRUE(temp_files(at("ckpt")).empty());
}

TEST_F(RunRecords, ConfigCopyThatCannotBeWrittenLeavesAFailedFolder) {
  // A config file of 100 KiB (a long comment, then an include) cannot be copied into the run
  // folder under a 64 KiB limit.
  std::ofstream(at("big.yaml")) << "# " << std::string(100 * 1024, 'x') << "\ninclude: [" << config("random_walk.yaml")
                                << "]\n";
  const Result r = run_horde_with_file_limit("run " + at("big.yaml").string() + " run.steps=10 --quiet --out " +
                                                 at("copy").string(),
                                             64);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find((at("copy") / "config" / "big.yaml").string() + ": cannot write: File too large"),
            std::string::npos)
      << r.out;
  const json status = read_json(at("copy") / "status.json");
  EXPECT_EQ(status.at("status"), "failed");
  EXPECT_NE(status.at("reason").get<std::string>().find("recording the run's inputs: "), std::string::npos);
  EXPECT_TRUE(temp_files(at("copy")).empty());
}

TEST_F(RunRecords, RecordedConfigWithALuaFileRunsAsIs) {
  // config.yaml names the folder's copy of the Lua file (lua/cum.lua), so it runs from
  // anywhere, to the same results; and the run it records resumes as before.
  std::ofstream(at("cum.lua")) << "function moving_right(s) return s.velocity > 0 and 1 or 0 end\n";
  std::ofstream(at("cfg.yaml")) << "include: [" << config("mountain_car.yaml") << "]\n"
                                << "demons:\n"
                                   "  - name: right\n"
                                   "    learner: {type: td, alpha: 0.01}\n"
                                   "    question: {target: explore, gamma: 0.9, r: {file: cum.lua, function: moving_right}}\n"
                                   "    answer: {behaviour: explore, features: tiles, lambda: 0.5}\n";
  ASSERT_EQ(run_horde("run " + at("cfg.yaml").string() + " run.steps=600 --quiet --out " + at("first").string()).status, 0);
  EXPECT_NE(read(at("first") / "config.yaml").find("file: lua/cum.lua"), std::string::npos);
  const Result r = run_horde("run " + (at("first") / "config.yaml").string() + " --quiet --out " + at("again").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(read(at("first") / "metrics.csv"), read(at("again") / "metrics.csv"));
  EXPECT_EQ(read(at("first") / "config.yaml"), read(at("again") / "config.yaml"));
}

// The value column of metrics.csv rows for (demon, metric), in order.
std::vector<double> metric_values(const std::string& csv, const std::string& demon, const std::string& metric) {
  std::vector<double> out;
  std::istringstream lines(csv);
  const std::string key = "," + demon + "," + metric + ",";
  for (std::string line; std::getline(lines, line);)
    if (const auto at = line.find(key); at != std::string::npos) out.push_back(std::stod(line.substr(at + key.size())));
  return out;
}

TEST_F(RunRecords, IntervalMeansAreTheMeansOfTheStepSamples) {
  const std::string base = "run " + config("random_walk.yaml") + " run.steps=300 --quiet";
  ASSERT_EQ(run_horde(base + " run.log.interval=1 --out " + at("every").string()).status, 0);
  ASSERT_EQ(run_horde(base + " run.log.interval=100 run.log.means=true --out " + at("means").string()).status, 0);
  const std::vector<double> samples = metric_values(read(at("every") / "metrics.csv"), "v_target", "td_error");
  const std::vector<double> means = metric_values(read(at("means") / "metrics.csv"), "v_target", "td_error_mean");
  ASSERT_EQ(samples.size(), 300u);
  ASSERT_EQ(means.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    double sum = 0;
    for (std::size_t s = 100 * k; s < 100 * (k + 1); ++s) sum += samples[s];
    EXPECT_NEAR(means[k], sum / 100, 1e-8) << "interval " << k;
  }
  // The samples are logged as before, beside the means.
  EXPECT_EQ(metric_values(read(at("means") / "metrics.csv"), "v_target", "td_error"),
            (std::vector<double>{samples[99], samples[199], samples[299]}));
}

TEST_F(RunRecords, IntervalMeansResumeBitIdentically) {
  const std::string base = "run " + config("random_walk.yaml") +
                           " run.log.means=true run.log.interval=700 run.checkpoint_every=1000 --quiet";
  ASSERT_EQ(run_horde(base + " run.steps=4000 --out " + at("straight").string()).status, 0);
  ASSERT_EQ(run_horde(base + " run.steps=2500 --out " + at("extended").string()).status, 0);
  ASSERT_EQ(run_horde("run --resume " + at("extended").string() + " run.steps=4000 --quiet").status, 0);
  EXPECT_EQ(read(at("straight") / "metrics.csv"), read(at("extended") / "metrics.csv"));
  EXPECT_NE(read(at("straight") / "metrics.csv").find(",td_error_mean,"), std::string::npos);
}

TEST_F(RunRecords, KilledRunIsRecognisedAndItsResumeSaysWhatItDrops) {
  // Heartbeat every 256 steps (run.record.heartbeat=0): status.json shows how far metrics.csv is whole.
  const pid_t pid = start_horde({"run", config("mountain_car.yaml"), "run.steps=0", "run.episodes=100000",
                                 "run.checkpoint_every=2000", "run.log.interval=100", "run.record.heartbeat=0",
                                 "--quiet", "--out", at("killed").string()});
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  json status;
  while (std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    try {
      status = read_json(at("killed") / "status.json");
    } catch (const std::exception&) {
      continue;
    }
    if (status.value("checkpoint_step", 0) >= 2000 && status.contains("metrics_bytes")) break;
  }
  ASSERT_EQ(status.value("status", ""), "running") << status.dump();
  ASSERT_TRUE(status.contains("metrics_bytes")) << status.dump();
  EXPECT_EQ(status.at("pid").get<int>(), pid);

  Result r = run_horde("run --resume " + at("killed").string() + " --quiet");  // while it still runs
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("the run is still running (pid " + std::to_string(pid) + "); stop it before resuming"),
            std::string::npos)
      << r.out;

  kill(pid, SIGKILL);
  int raw = 0;
  waitpid(pid, &raw, 0);
  r = run_horde("report " + at("killed").string() + " --out " + at("report").string());
  EXPECT_NE(r.out.find("killed (left out)"), std::string::npos) << r.out;

  // A torn last row, as a kill in the middle of a write leaves (the kill may also have come
  // just after a checkpoint, with nothing written since).
  std::ofstream(at("killed") / "metrics.csv", std::ios::app) << "99999,torn";
  r = run_horde("run --resume " + at("killed").string() + " run.episodes=3 --quiet");
  EXPECT_NE(r.out.find("resume: dropping what was written after the checkpoint at step "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("metrics.csv "), std::string::npos) << r.out;
}

}  // namespace
