// `horde sweep`, `horde run -m`, `horde run-cell` and `horde report` end to end through the
// real binary: a 2 variants x 2 seeds sweep on Mountain Car (a few episodes) writes its
// folder, statuses, report and SQLite index; an interrupted sweep exits 130 and --resume
// runs only the missing cells; --emit + run-cell + report give the same table.
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "apps/horde/cell_pool.h"
#include "tests/apps/cli_helpers.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using horde::testing::config;
using horde::testing::read;
using horde::testing::Result;
using horde::testing::run_horde;
using horde::testing::start_horde;

class SweepCli : public horde::testing::TempFolderTest {
 protected:
  SweepCli() : TempFolderTest("sweep_cli") {}
  std::string at(const std::string& name) const { return (dir_ / name).string(); }

  // A sweep file of two variants x two seeds on Mountain Car with `episodes` episodes.
  std::string sweep_file(int episodes) const {
    const std::string path = at("ablation.yaml");
    std::ofstream(path) << "base: " << config("mountain_car.yaml") << "\n"
                        << "overrides: [run.episodes=" << episodes << "]\n"
                        << "variants:\n"
                        << "  base: []\n"
                        << "  short_trace: [demons.drive.answer.lambda=0.5]\n"
                        << "seeds: [1, 2]\n"
                        << "metrics: {mean_episode_steps: lower, demons.drive.mean_abs_td_error: lower}\n";
    return path;
  }
};

json read_json(const fs::path& p) { return json::parse(read(p)); }

std::vector<std::string> statuses(const fs::path& sweep) {
  std::vector<std::string> out;
  const json doc = read_json(sweep / "status.json");
  for (const json& cell : doc["cells"]) out.push_back(cell["status"]);
  return out;
}

// The rows of the runs table: "variant seed status config_hash", in order.
std::vector<std::string> index_rows(const fs::path& file) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* stmt = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(db, "SELECT variant, seed, status, config_hash FROM runs ORDER BY variant, seed", -1,
                               &stmt, nullptr),
            SQLITE_OK);
  std::vector<std::string> rows;
  while (sqlite3_step(stmt) == SQLITE_ROW) {
    std::string row;
    for (int k = 0; k < 4; ++k) {
      if (k) row += ' ';
      row += reinterpret_cast<const char*>(sqlite3_column_text(stmt, k));
    }
    rows.push_back(row);
  }
  sqlite3_finalize(stmt);
  sqlite3_close(db);
  return rows;
}

// One number from the metrics table.
double indexed_metric(const fs::path& file, const std::string& variant, int seed, const std::string& metric) {
  sqlite3* db = nullptr;
  sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
  sqlite3_stmt* stmt = nullptr;
  sqlite3_prepare_v2(db, "SELECT value FROM metrics WHERE variant = ?1 AND seed = ?2 AND metric = ?3", -1, &stmt, nullptr);
  sqlite3_bind_text(stmt, 1, variant.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_int(stmt, 2, seed);
  sqlite3_bind_text(stmt, 3, metric.c_str(), -1, SQLITE_TRANSIENT);
  const double value = sqlite3_step(stmt) == SQLITE_ROW ? sqlite3_column_double(stmt, 0) : -1;
  sqlite3_finalize(stmt);
  sqlite3_close(db);
  return value;
}

std::string config_hash(const fs::path& run) { return read_json(run / "meta.json")["config_hash"]; }

TEST_F(SweepCli, SweepFileRunsEveryCellAndReports) {
  const Result r = run_horde("sweep " + sweep_file(3) + " --jobs 2 --out " + at("sweep"));
  ASSERT_EQ(r.status, 0) << r.out;
  const fs::path sweep = dir_ / "sweep";
  for (const char* f : {"command.txt", "sweep.json", "cells.jsonl", "status.json", "index.sqlite", "report.md", "report.csv"})
    EXPECT_TRUE(fs::exists(sweep / f)) << f;
  EXPECT_NE(read(sweep / "command.txt").find(" sweep " + sweep_file(3) + " --jobs 2 --out "), std::string::npos);
  EXPECT_EQ(statuses(sweep), (std::vector<std::string>{"done", "done", "done", "done"}));
  std::vector<std::string> folders;
  std::istringstream lines(read(sweep / "cells.jsonl"));
  for (std::string line; std::getline(lines, line);) folders.push_back(json::parse(line)["folder"]);
  EXPECT_EQ(folders, (std::vector<std::string>{"cells/base/seed1", "cells/base/seed2", "cells/short_trace/seed1",
                                               "cells/short_trace/seed2"}));
  for (const auto& f : folders) EXPECT_NE(read(sweep / f / "status.json").find("\"done\""), std::string::npos) << f;
  EXPECT_NE(read(sweep / "cells/short_trace/seed2/overrides.txt").find("demons.drive.answer.lambda=0.5\nrun.seed=2\n"),
            std::string::npos);

  // The index: one row per run with its config hash and metrics.
  const std::string h = config_hash(sweep / "cells/base/seed1");
  EXPECT_EQ(index_rows(sweep / "index.sqlite"),
            (std::vector<std::string>{"base 1 done " + h, "base 2 done " + config_hash(sweep / "cells/base/seed2"),
                                      "short_trace 1 done " + config_hash(sweep / "cells/short_trace/seed1"),
                                      "short_trace 2 done " + config_hash(sweep / "cells/short_trace/seed2")}));
  const double steps1 = read_json(sweep / "cells/base/seed1/summary.json")["mean_episode_steps"];
  const double steps2 = read_json(sweep / "cells/base/seed2/summary.json")["mean_episode_steps"];
  EXPECT_DOUBLE_EQ(indexed_metric(sweep / "index.sqlite", "base", 1, "mean_episode_steps"), steps1);

  // The report: the base first, its mean the mean over seeds, the variant's change, a paired test.
  const std::string csv = read(sweep / "report.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "metric,better,variant,baseline,changes,n,mean,sd,ci_low,ci_high,p_paired,pairs,best");
  std::vector<std::string> rows;
  std::istringstream csv_lines(csv);
  for (std::string line; std::getline(csv_lines, line);) rows.push_back(line);
  ASSERT_EQ(rows.size(), 5u) << csv;
  char mean[32];
  std::snprintf(mean, sizeof mean, "%.10g", (steps1 + steps2) / 2);
  EXPECT_EQ(rows[1].rfind(std::string("mean_episode_steps,lower,base,1,,2,") + mean + ",", 0), 0u) << rows[1];
  EXPECT_EQ(rows[2].rfind("mean_episode_steps,lower,short_trace,0,demons.drive.answer.lambda=0.5,2,", 0), 0u) << rows[2];
  EXPECT_TRUE(std::regex_search(rows[2], std::regex(",[0-9.e-]+,2,[01]$"))) << rows[2];  // p-value over 2 pairs
  const std::string md = read(sweep / "report.md");
  EXPECT_NE(md.find("| metric | variant | changes from the base | n | mean | sd | 95 % CI | p (paired t vs base) | |"),
            std::string::npos);
  EXPECT_NE(md.find("| mean_episode_steps (lower is better) | base (base) | (none) | 2 | "), std::string::npos) << md;
  EXPECT_NE(md.find("| mean_episode_steps (lower is better) | short_trace | demons.drive.answer.lambda=0.5 | 2 | "),
            std::string::npos) << md;
  EXPECT_EQ(std::count(md.begin(), md.end(), '\n'), 6) << md;  // header, rule, 2 metrics x 2 variants
  EXPECT_NE(r.out.find(md), std::string::npos) << "the sweep prints its report";
}

TEST_F(SweepCli, VariantsOnTheirOwnConfigsRunEachItsConfig) {
  const std::string path = at("two_configs.yaml");
  std::ofstream(path) << "variants:\n"
                      << "  car: {config: " << config("mountain_car.yaml") << ", overrides: [run.episodes=2]}\n"
                      << "  walk: {config: " << config("random_walk.yaml") << ", overrides: [run.steps=500]}\n"
                      << "seeds: [1]\n";
  const Result r = run_horde("sweep " + path + " --jobs 2 --out " + at("sweep"));
  ASSERT_EQ(r.status, 0) << r.out;
  const fs::path sweep = dir_ / "sweep";
  EXPECT_EQ(statuses(sweep), (std::vector<std::string>{"done", "done"}));
  std::istringstream lines(read(sweep / "cells.jsonl"));
  std::vector<std::string> bases;
  for (std::string line; std::getline(lines, line);) bases.push_back(json::parse(line)["base"]);
  EXPECT_EQ(bases, (std::vector<std::string>{fs::absolute(config("mountain_car.yaml")).lexically_normal().string(),
                                             fs::absolute(config("random_walk.yaml")).lexically_normal().string()}));
  EXPECT_NE(read(sweep / "cells/car/seed1/config.yaml").find("mountain_car"), std::string::npos);
  EXPECT_NE(read(sweep / "cells/walk/seed1/config.yaml").find("random_walk"), std::string::npos);
  EXPECT_NE(read(sweep / "report.md").find("| walk | config random_walk.yaml; run.steps=500 |"), std::string::npos)
      << read(sweep / "report.md");
}

TEST_F(SweepCli, RunDashMSweepsCommaListsAndRanges) {
  const Result r = run_horde("run " + config("mountain_car.yaml") +
                             " -m run.episodes=2 demons.drive.answer.lambda=0,0.5 run.seed='range(1,3)' --jobs 2 --out " +
                             at("sweep"));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("4 cells (2 variants x 2 seeds)"), std::string::npos) << r.out;
  for (const char* f : {"cells/lambda=0/seed1", "cells/lambda=0/seed2", "cells/lambda=0.5/seed1", "cells/lambda=0.5/seed2"})
    EXPECT_NE(read(dir_ / "sweep" / f / "status.json").find("\"done\""), std::string::npos) << f;
  EXPECT_NE(read(dir_ / "sweep/report.md").find("| lambda=0.5 | demons.drive.answer.lambda=0.5 | 2 |"), std::string::npos);
  // Without -m a comma list is one (string) value, and the error says how to sweep.
  const Result plain = run_horde("run " + config("mountain_car.yaml") + " run.seed=1,2 --out " + at("plain"));
  EXPECT_EQ(plain.status, 2) << plain.out;
  EXPECT_NE(plain.out.find("to run once per value, add -m"), std::string::npos) << plain.out;
}


TEST_F(SweepCli, InterruptedSweepExits130AndResumesOnlyTheMissingCells) {
  const fs::path sweep = dir_ / "sweep";
  const pid_t pid =
      start_horde({"sweep", sweep_file(300), "--jobs", "1", "--out", sweep.string()}, (dir_ / "log.txt").string());
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (read(sweep / "cells/base/seed1/status.json").find("\"done\"") == std::string::npos &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  kill(pid, SIGINT);
  int raw = 0;
  waitpid(pid, &raw, 0);
  ASSERT_TRUE(WIFEXITED(raw)) << read(dir_ / "log.txt");
  ASSERT_EQ(WEXITSTATUS(raw), 130) << read(dir_ / "log.txt");
  const std::vector<std::string> after = statuses(sweep);
  ASSERT_EQ(after[0], "done") << read(dir_ / "log.txt");
  ASSERT_EQ(after[3], "interrupted") << "the sweep ended before it could be interrupted (a very slow machine?)";
  std::size_t done = 0;
  for (const auto& s : after) {
    EXPECT_TRUE(s == "done" || s == "interrupted") << s;
    done += s == "done";
  }
  EXPECT_NE(read(dir_ / "log.txt").find("resume with: horde sweep --resume " + sweep.string()), std::string::npos);
  std::ofstream(sweep / "cells/base/seed1/marker") << "kept";

  const Result r = run_horde("sweep --resume " + sweep.string() + " --jobs 2");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find(std::to_string(4 - done) + " to run"), std::string::npos) << r.out;
  EXPECT_EQ(read(sweep / "cells/base/seed1/marker"), "kept") << "a done cell is not run again";
  EXPECT_EQ(statuses(sweep), (std::vector<std::string>{"done", "done", "done", "done"}));
  const std::vector<std::string> rows = index_rows(sweep / "index.sqlite");
  ASSERT_EQ(rows.size(), 4u);
  for (const auto& row : rows) EXPECT_NE(row.find(" done "), std::string::npos) << row;
  EXPECT_TRUE(fs::exists(sweep / "report.md"));
}

// The pid of the process whose command line holds `needle` (0 when none).
pid_t find_process(const std::string& needle) {
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmdline = read(e.path() / "cmdline");
    std::replace(cmdline.begin(), cmdline.end(), '\0', ' ');
    if (cmdline.find(needle) != std::string::npos && cmdline.find(" run ") != std::string::npos) return std::stoi(name);
  }
  return 0;
}

TEST_F(SweepCli, AKilledCellLeavesTheOthersTheIndexAndTheReportIntact) {
  const fs::path sweep = dir_ / "sweep";
  const pid_t pid =
      start_horde({"sweep", sweep_file(300), "--jobs", "1", "--out", sweep.string()}, (dir_ / "log.txt").string());
  const std::string victim = (sweep / "cells/base/seed2").string();
  pid_t cell = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!(cell = find_process("--out " + victim)) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_NE(cell, 0) << read(dir_ / "log.txt");
  kill(cell, SIGKILL);
  int raw = 0;
  waitpid(pid, &raw, 0);
  const std::string log = read(dir_ / "log.txt");
  ASSERT_TRUE(WIFEXITED(raw)) << log;
  EXPECT_EQ(WEXITSTATUS(raw), 1) << log;
  EXPECT_NE(log.find("killed (9): base, seed 2"), std::string::npos) << log;
  EXPECT_EQ(statuses(sweep), (std::vector<std::string>{"done", "killed", "done", "done"}));
  const std::vector<std::string> rows = index_rows(sweep / "index.sqlite");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[1].substr(0, 14), "base 2 killed ");
  for (std::size_t k : {0u, 2u, 3u}) EXPECT_NE(rows[k].find(" done "), std::string::npos) << rows[k];
  const std::string md = read(sweep / "report.md");
  EXPECT_NE(md.find("| mean_episode_steps (lower is better) | base (base) | (none) | 1 | "), std::string::npos) << md;
  EXPECT_NE(md.find("note: base, seed 2: killed (left out)"), std::string::npos) << md;
}

TEST_F(SweepCli, EmittedManifestRunsCellByCellIntoOneReport) {
  const fs::path sweep = dir_ / "sweep";
  const Result emitted = run_horde("sweep " + sweep_file(2) + " --out " + sweep.string() + " --emit " + at("cells.jsonl"));
  ASSERT_EQ(emitted.status, 0) << emitted.out;
  EXPECT_NE(emitted.out.find("4 cells written to " + at("cells.jsonl")), std::string::npos) << emitted.out;
  EXPECT_FALSE(fs::exists(sweep / "cells")) << "--emit runs nothing";
  for (int k = 0; k < 4; ++k) {
    const Result cell = run_horde("run-cell " + at("cells.jsonl") + " --index " + std::to_string(k));
    ASSERT_EQ(cell.status, 0) << cell.out;
  }
  const Result bad = run_horde("run-cell " + at("cells.jsonl") + " --index 4");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find("--index 4: the manifest has 4 cells (0..3)"), std::string::npos) << bad.out;
  EXPECT_EQ(index_rows(sweep / "index.sqlite").size(), 4u);
  const Result report = run_horde("report " + sweep.string());
  ASSERT_EQ(report.status, 0) << report.out;
  EXPECT_NE(report.out.find("| short_trace | demons.drive.answer.lambda=0.5 | 2 |"), std::string::npos) << report.out;
  EXPECT_EQ(read(sweep / "report.md").substr(0, 20), report.out.substr(0, 20));
  // Each variant's learning curve over its seeds (episode length, mean and band), as PNG.
  EXPECT_NE(report.out.find("curves: " + (sweep / "curves.png").string()), std::string::npos) << report.out;
  EXPECT_EQ(read(sweep / "curves.png").substr(0, 4), "\x89PNG");
  // --emit may name the sweep folder's own cell list.
  const fs::path own = dir_ / "own";
  const Result inside = run_horde("sweep " + sweep_file(2) + " --out " + own.string() + " --emit " + (own / "cells.jsonl").string());
  ASSERT_EQ(inside.status, 0) << inside.out;
  const std::string listed = read(own / "cells.jsonl");
  EXPECT_EQ(std::count(listed.begin(), listed.end(), '\n'), 4) << listed;
}

// Two sweeps with variants of the same names: the report keeps them apart (the later ones
// under their folder's name) and says so, instead of pooling their seeds.
TEST_F(SweepCli, SameVariantNamesFromTwoSweepsStayApart) {
  ASSERT_EQ(run_horde("sweep " + sweep_file(2) + " --jobs 2 --out " + at("first")).status, 0);
  ASSERT_EQ(run_horde("sweep " + sweep_file(3) + " --jobs 2 --out " + at("second")).status, 0);
  const Result r = run_horde("report " + at("first") + " " + at("second") + " --out " + at("both"));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("| second/short_trace |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| second/base |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("variant base of " + at("second") + " shown as second/base"), std::string::npos) << r.out;
}

TEST_F(SweepCli, AFailingCellIsReportedAndTheOthersKeepGoing) {
  const fs::path sweep = dir_ / "sweep";
  ASSERT_EQ(run_horde("sweep " + sweep_file(2) + " --out " + sweep.string() + " --emit " + at("cells.jsonl")).status, 0);
  // Break cell 2 (short_trace, seed 1) behind the sweep's back: its run exits 2.
  std::string cells = read(sweep / "cells.jsonl");
  const auto line = cells.find("\"index\":2");
  ASSERT_NE(line, std::string::npos) << cells;
  cells.insert(cells.find("\"overrides\":[", line) + 13, "\"demons.drive.answer.lamda=0\",");
  std::ofstream(sweep / "cells.jsonl", std::ios::trunc) << cells;
  const Result r = run_horde("sweep --resume " + sweep.string() + " --jobs 2");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("failed (2): short_trace, seed 1: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 of 4 cells failed"), std::string::npos) << r.out;
  EXPECT_EQ(statuses(sweep), (std::vector<std::string>{"done", "done", "failed", "done"}));
  const std::vector<std::string> rows = index_rows(sweep / "index.sqlite");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[2].substr(0, 21), "short_trace 1 failed ");
  const std::string md = read(sweep / "report.md");
  EXPECT_NE(md.find("| short_trace | demons.drive.answer.lambda=0.5 | 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("note: short_trace, seed 1: failed (left out)"), std::string::npos) << md;
}

// A cell's exit status says how it ended: a run stopped by SIGINT/SIGTERM exits 130 and its
// cell is interrupted (to run again on --resume), not failed.
TEST(CellOutcome, ExitStatus130IsAnInterruptedCell) {
  EXPECT_EQ(horde::outcome_of(W_EXITCODE(0, 0)).status, "done");
  EXPECT_EQ(horde::outcome_of(W_EXITCODE(1, 0)).status, "failed");
  EXPECT_EQ(horde::outcome_of(W_EXITCODE(2, 0)).status, "failed");
  const horde::CellOutcome stopped = horde::outcome_of(W_EXITCODE(130, 0));
  EXPECT_EQ(stopped.status, "interrupted");
  EXPECT_EQ(stopped.exit_code, 130);
  EXPECT_EQ(horde::outcome_of(SIGKILL).status, "killed");
}

TEST_F(SweepCli, HelpListsTheNewCommandsAndBadFlagsExitTwo) {
  const Result help = run_horde("help");
  ASSERT_EQ(help.status, 0);
  for (const char* line : {"  sweep SWEEP.yaml [--jobs N] [--out DIR]", "  sweep --resume DIR", "  run -m CONFIG key=a,b,c",
                           "  run-cell MANIFEST --index I", "  report DIR [DIR ...] [--out DIR]"})
    EXPECT_NE(help.out.find(line), std::string::npos) << line;
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"sweep " + config("mountain_car.yaml") + " -m --jobs 0", "--jobs: expected an integer >= 1, got '0'"},
      {"check " + config("mountain_car.yaml") + " -m", "-m goes with run or sweep"},
      {"run " + config("mountain_car.yaml") + " --jobs 2", "--jobs goes with sweep (or run -m)"},
      {"run-cell cells.jsonl", "run-cell: expected MANIFEST --index I"},
      {"run-cell cells.jsonl --index -1", "--index: expected an integer >= 0, got '-1'"},
      {"report", "report: expected one or more sweep or run folders"},
      {"sweep --resume " + at("nowhere"), "not a sweep folder (no sweep.json)"},
      {"sweep --resume " + at("x") + " run.seed=2", "sweep --resume DIR: the sweep continues as recorded in DIR"}};
  for (const auto& [args, message] : bad) {
    const Result r = run_horde(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << args << "\n" << r.out;
  }
}

TEST_F(SweepCli, ReportComparesRunFoldersByTheirConfigDiff) {
  ASSERT_EQ(run_horde("run " + config("random_walk.yaml") + " run.steps=2000 --quiet --out " + at("a")).status, 0);
  ASSERT_EQ(run_horde("run " + config("random_walk.yaml") + " run.steps=2000 demons.v_target.answer.lambda=0.9 --quiet --out " +
                      at("b")).status, 0);
  const Result r = run_horde("report " + at("a") + " " + at("b") + " --out " + at("report"));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("| demons.v_target.mean_abs_td_error (lower is better) | " + at("b") +
                       " | demons.v_target.answer.lambda: 0.5 -> 0.9 | 1 | "),
            std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(dir_ / "report/report.csv"));
}

}  // namespace
