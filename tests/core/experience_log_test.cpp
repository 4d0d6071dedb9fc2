// Recording a run's experience and replaying it: the same demons learn bit-identical
// predictions offline; malformed files are rejected with the byte offset and what was expected.
#include "tests/core/blueprint_helpers.h"
#include "core/horde/experience_log.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/environments/mountain_car.h"
#include "core/environments/random_walk.h"

namespace horde {
namespace {

using testing::policy;

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("horde_" + std::to_string(::getpid()) + "_" + name)).string();
}

HordeBlueprint walk_blueprint() {
  HordeBlueprint b;
  b.signals = {{"zero", 0.0, nullptr}, {"one", 1.0, nullptr}, {"lam", 0.7, nullptr}};
  b.features = {{"tabular", std::make_shared<OneHotFeatureMap>(0, 9)}};
  b.policies = {policy("behave", PolicyKind::fixed, {0.5, 0.5}), policy("left", PolicyKind::fixed, {0.9, 0.1})};
  b.behaviour = "behave";
  for (int k = 0; k < 3; ++k) {
    DemonDecl d;
    d.name = "d" + std::to_string(k);
    d.learner = k == 2 ? LearnerKind::td : LearnerKind::gtd;
    d.alpha = 0.05 + 0.01 * k;
    d.alpha_w = 0.01;
    d.features = "tabular";
    d.target = k == 2 ? "behave" : "left";
    d.reward = "reward";
    d.z = "zero";
    d.gamma = "one";
    d.lambda = "lam";
    d.interest = "one";
    b.demons.push_back(d);
  }
  return b;
}

TEST(ExperienceLog, ReplayGivesBitIdenticalPredictions) {
  const std::string path = temp_path("walk.hxp");
  RandomWalk online_env(RandomWalkOptions{7});
  HordeModel model(walk_blueprint(), online_env.signals(), online_env.num_actions());
  Horde online(model, online_env, 3);
  online.start();
  {
    ExperienceWriter writer(path, online_env.signals(), online_env.num_actions());
    writer.record(online);
    for (int t = 0; t < 2000; ++t) {
      online.step();
      writer.record(online);
    }
  }
  ReplayEnvironment replay_env(path);
  ASSERT_EQ(replay_env.signals().names(), online_env.signals().names());
  HordeModel replay_model(walk_blueprint(), replay_env.signals(), replay_env.num_actions());
  Horde offline(replay_model, replay_env, 999);  // the seed is irrelevant: actions come from the file
  offline.set_action_source(&replay_env);
  offline.start();
  for (int t = 0; t < 2000; ++t) offline.step();
  for (Index d = 0; d < 3; ++d) {
    EXPECT_EQ(offline.report(d).prediction, online.report(d).prediction);
    EXPECT_EQ(offline.report(d).delta, online.report(d).delta);
    EXPECT_EQ(offline.predict(d), online.predict(d));
  }
  EXPECT_GT(online.episodes(), 50u);
  EXPECT_THROW(offline.step(), EndOfExperience);
  std::remove(path.c_str());
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string message_of(const std::string& path) {
  try {
    ReplayEnvironment env(path);
    env.reset(0);
    for (int t = 0; t < 10; ++t) env.step(env.next_action().first);
  } catch (const ExperienceFileError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ExperienceLog, RejectsFilesThatAreNotRecordings) {
  const std::string path = temp_path("bad.hxp");
  write_bytes(path, "definitely not a recording");
  EXPECT_EQ(message_of(path), path + ": byte 0: not a Horde experience file (bad magic)");
  EXPECT_EQ(message_of(path + ".missing"), path + ".missing: cannot open the experience file");
  std::remove(path.c_str());
}

TEST(ExperienceLog, RejectsTruncatedRecordsAndBadActions) {
  const std::string path = temp_path("cut.hxp");
  MountainCar env;
  {
    ExperienceWriter writer(path, env.signals(), env.num_actions());
    HordeBlueprint b;
    b.policies = {policy("u", PolicyKind::uniform)};
    b.behaviour = "u";
    HordeModel model(b, env.signals(), env.num_actions());
    Horde h(model, env, 1);
    h.start();
    writer.record(h);
    h.step();
    writer.record(h);
  }
  const auto size = std::filesystem::file_size(path);
  std::filesystem::resize_file(path, size - 5);
  // magic, 3 u32, 2 names, 2 range flags (Mountain Car declares no ranges)
  const std::string header_bytes = std::to_string(8 + 4 * 3 + (4 + 8) + (4 + 8) + 2);
  const std::string first_record = std::to_string(std::stoi(header_bytes) + 1 + 16 + 16 + 12);
  EXPECT_EQ(message_of(path), path + ": byte " + first_record + ": truncated record (action, behaviour probability)");
  // An action the recording's environment does not have.
  std::filesystem::resize_file(path, std::stoul(first_record));
  {
    std::ofstream out(path, std::ios::binary | std::ios::app);
    const std::uint8_t mid = 1;
    const double zero = 0, obs[2] = {0, 0}, prob = 0.5;
    const std::uint32_t action = 7;
    out.write(reinterpret_cast<const char*>(&mid), 1);
    out.write(reinterpret_cast<const char*>(&zero), 8);
    out.write(reinterpret_cast<const char*>(&zero), 8);
    out.write(reinterpret_cast<const char*>(obs), 16);
    out.write(reinterpret_cast<const char*>(&action), 4);
    out.write(reinterpret_cast<const char*>(&prob), 8);
  }
  const std::string end = std::to_string(std::stoul(first_record) + 1 + 16 + 16 + 12);
  EXPECT_EQ(message_of(path), path + ": byte " + end + ": action 7 out of range (the recording has 3 actions)");
  std::remove(path.c_str());
}

}  // namespace
// Version 2 keeps each signal's declared range, so that a tile coder relying on the ranges
// (soccer_roles' state variables) is built the same offline as online.
TEST(ExperienceLog, DeclaredRangesAreReplayed) {
  const std::string path = temp_path("ranges.hxp");
  const SignalTable signals({"angle", "count"}, {SignalRange{-1.5, 1.5}, std::nullopt});
  { ExperienceWriter writer(path, signals, 2); }
  ReplayEnvironment replay(path);
  ASSERT_EQ(replay.signals().names(), signals.names());
  ASSERT_TRUE(replay.signals().range(0).has_value());
  EXPECT_EQ(replay.signals().range(0)->min, -1.5);
  EXPECT_EQ(replay.signals().range(0)->max, 1.5);
  EXPECT_FALSE(replay.signals().range(1).has_value());
  std::remove(path.c_str());
}

}  // namespace horde
