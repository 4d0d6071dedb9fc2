// `horde list` end to end: the run: section's keys (type, default, one-line doc, nested maps
// indented), sections by name, `list keys CONFIG` (every key path of the resolved config, as
// the bash completion offers them), and the located errors of bad sections and configs.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "tests/apps/cli_helpers.h"

namespace horde {
namespace {

using testing::config;
using testing::read;
using testing::Result;
using testing::run_horde;

class ListCommand : public testing::TempFolderTest {
 protected:
  ListCommand() : TempFolderTest("horde_list") {}
};

// Whether `text` holds `line` as a whole line.
bool has_line(const std::string& text, const std::string& line) {
  return ("\n" + text).find("\n" + line + "\n") != std::string::npos;
}

TEST_F(ListCommand, RunSectionListsEveryRunKeyWithTypeDefaultAndDoc) {
  const Result r = run_horde("list run");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out.rfind("run (the keys of a config's run: section):\n", 0), 0u) << r.out;
  EXPECT_TRUE(has_line(r.out, "  steps (an integer >= 0, default 100000): step limit (0: none)")) << r.out;
  EXPECT_TRUE(has_line(r.out, "  threads (an integer >= 1, default 1): learning threads (results do not depend on it)"))
      << r.out;
  EXPECT_TRUE(has_line(r.out, "  plot (a boolean (true or false), default false): write learning_curve.png into the "
                              "run folder at the end (gnuplot; as `horde plot`)"))
      << r.out;
  // Nested maps: their keys indented below them, with their own defaults.
  EXPECT_TRUE(has_line(r.out, "  log (a map): logging")) << r.out;
  EXPECT_TRUE(has_line(r.out, "      interval (an integer >= 1, default 1000): steps between two log lines")) << r.out;
  EXPECT_TRUE(has_line(r.out, "      metrics (a list of one of: prediction, td_error, rupee, ude, default [prediction, "
                              "td_error, ude]): per-demon metrics to log (rupee is opt-in: two weight-sized vectors per "
                              "demon)"))
      << r.out;
  EXPECT_TRUE(has_line(r.out, "      folder (a string, default runs): folder that holds the run folders")) << r.out;
  EXPECT_TRUE(has_line(r.out, "  compare_with (one of: none, hand_tuned, static, scram, default none): soccer_roles: "
                              "also play this strategy on the same game seeds and report it beside ours"))
      << r.out;
  // Only that section.
  EXPECT_EQ(r.out.find("learners ("), std::string::npos) << r.out;
}

TEST_F(ListCommand, WholeListEndsWithTheRunKeys) {
  const Result r = run_horde("list");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto learners = r.out.find("learners ("), run = r.out.find("run (the keys of a config's run: section):");
  ASSERT_NE(learners, std::string::npos);
  ASSERT_NE(run, std::string::npos) << r.out;
  EXPECT_LT(learners, run);
  EXPECT_NE(r.out.find("  checkpoint_every (an integer >= 0, default 0): "), std::string::npos);
}

TEST_F(ListCommand, KeysOfAConfigAreItsResolvedKeyPaths) {
  const Result r = run_horde("list keys " + config("mountain_car.yaml"));
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* path : {"environment", "environment.type", "environment.step_limit", "features.tiles.tilings",
                           "features.tiles.variables[0].signal", "demons.drive", "demons.drive.answer.lambda",
                           "demons.speed_soon.question.r", "run.seed", "run.log.interval", "run.record.folder"})
    EXPECT_TRUE(has_line(r.out, path)) << path << "\n" << r.out;
  EXPECT_FALSE(has_line(r.out, "demons[0]")) << r.out;  // named elements go by name
  // Overrides apply: a demon added on the command line is listed.
  const Result added = run_horde("list keys " + config("mountain_car.yaml") +
                                 " '+demons.extra={learner: {type: td, alpha: 0.1}, question: {target: explore, "
                                 "gamma: 0.5, r: 1}, answer: {behaviour: explore, features: tiles}}'");
  ASSERT_EQ(added.status, 0) << added.out;
  EXPECT_TRUE(has_line(added.out, "demons.extra.learner.alpha")) << added.out;
}

TEST_F(ListCommand, KeysOfNamesWithDotsUseBrackets) {
  // A name with a dot cannot be a path step: it is addressed in brackets, as overrides are.
  std::ofstream(dir_ / "dotted.yaml") << "include: [" << config("mountain_car.yaml") << "]\n"
                                      << "demons:\n  - {name: speed.soon, learner: {type: td, alpha: 0.1}, "
                                         "question: {target: explore, gamma: 0.5, r: 1}, "
                                         "answer: {behaviour: explore, features: tiles}}\n";
  const Result r = run_horde("list keys " + (dir_ / "dotted.yaml").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(has_line(r.out, "demons[speed.soon]")) << r.out;
  EXPECT_TRUE(has_line(r.out, "demons[speed.soon].learner.alpha")) << r.out;
  EXPECT_FALSE(has_line(r.out, "demons.speed.soon")) << r.out;
  // The bracketed path is one that overrides accept.
  const Result set = run_horde("print-config " + (dir_ / "dotted.yaml").string() +
                               " 'demons[speed.soon].learner.alpha=0.25'");
  ASSERT_EQ(set.status, 0) << set.out;
  EXPECT_NE(set.out.find("alpha: 0.25"), std::string::npos) << set.out;
}

// The `run.KEY` and `run.KEY: VALUE` (VALUE one word) that `text` names in backquotes: each KEY must be a key path
// of a resolved config (`list keys`), and `horde check` must take each KEY=VALUE, so that help
// and docs cannot send a reader to a key that does not exist (the replay environment's help
// once said `run.record: FILE`; the key is run.record.trajectory).
void expect_run_keys_exist(const std::string& text, const std::string& where) {
  const Result keys = run_horde("list keys " + config("random_walk.yaml"));
  ASSERT_EQ(keys.status, 0) << keys.out;
  const std::regex mention("`(run(\\.[a-z_]+)+)(: ([^` ]+))?`");  // a value is one word (not `run.hxp: byte 0: ...`)
  for (auto it = std::sregex_iterator(text.begin(), text.end(), mention); it != std::sregex_iterator(); ++it) {
    const std::string key = (*it)[1], value = (*it)[4];
    EXPECT_TRUE(has_line(keys.out, key)) << where << " names `" << key << "`, which is no key of a config";
    if (value.empty()) continue;
    const Result check = run_horde("check " + config("random_walk.yaml") + " '" + key + "=" + value + "'");
    EXPECT_EQ(check.status, 0) << where << " says `" << key << ": " << value << "`:\n" << check.out;
  }
}

TEST_F(ListCommand, RunKeysNamedByTheReplayHelpExist) {
  const Result r = run_horde("list environments");
  ASSERT_EQ(r.status, 0) << r.out;
  // The replay entry: its line and its parameters' (indented deeper), up to the next type.
  std::istringstream lines(r.out);
  std::string replay;
  bool inside = false;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("  ", 0) == 0 && line[2] != ' ') inside = line.rfind("  replay: ", 0) == 0;
    if (inside) replay += line + "\n";
  }
  ASSERT_FALSE(replay.empty()) << r.out;
  ASSERT_NE(replay.find("`run.record.trajectory: true`"), std::string::npos) << "where the file comes from:\n" << replay;
  expect_run_keys_exist(replay, "horde list environments (replay)");
  expect_run_keys_exist(run_horde("list").out, "horde list");
}

TEST_F(ListCommand, RunKeyCheckCatchesTheOldReplayHelp) {
  // The check itself fails on what the replay help once said, and on a key that is not there.
  EXPECT_NONFATAL_FAILURE(expect_run_keys_exist("the file a run recorded (`run.record: FILE`)", "old help"),
                          "old help says `run.record: FILE`");
  EXPECT_NONFATAL_FAILURE(expect_run_keys_exist("`run.recording`", "a typo"),
                          "a typo names `run.recording`, which is no key of a config");
}

TEST_F(ListCommand, RunKeysNamedByTheExperienceFormatExist) {
  const std::string doc = read(std::string(HORDE_SOURCE_DIR) + "/docs/EXPERIENCE_FORMAT.md");
  ASSERT_NE(doc.find("`run.record.trajectory: true`"), std::string::npos);
  expect_run_keys_exist(doc, "docs/EXPERIENCE_FORMAT.md");
}

TEST_F(ListCommand, BadInputIsRefusedWithItsReason) {
  const Result section = run_horde("list runs");
  EXPECT_EQ(section.status, 2);
  EXPECT_NE(section.out.find("list: unknown section 'runs' (expected learners, policies, questions, answers, features, "
                             "environments, run, or keys CONFIG)"),
            std::string::npos)
      << section.out;
  const Result two = run_horde("list run learners");
  EXPECT_EQ(two.status, 2);
  EXPECT_NE(two.out.find("list: expected at most one SECTION"), std::string::npos) << two.out;
  const Result no_config = run_horde("list keys");
  EXPECT_EQ(no_config.status, 2);
  EXPECT_NE(no_config.out.find("list keys: expected one CONFIG file"), std::string::npos) << no_config.out;
  // A config error: located, on stderr, exit 2, no keys.
  std::ofstream(dir_ / "bad.yaml") << "environment: {type: mountain_car}\nrun: {stepz: 10}\n";
  const Result bad = run_horde("list keys " + (dir_ / "bad.yaml").string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find("bad.yaml:2:7: error: run.stepz: unknown key"), std::string::npos) << bad.out;
  EXPECT_EQ(bad.out.find("run.seed"), std::string::npos) << bad.out;
}

}  // namespace
}  // namespace horde
