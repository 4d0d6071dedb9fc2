// `horde check` evaluates every function of a config once on a sample state: a misspelt signal
// inside Lua, a Lua error or a Lua policy that returns no distribution is a located error at
// check time (exit 2, the Lua file:line, did-you-mean), not a failure at step 0 of a run.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "tests/apps/cli_helpers.h"

namespace {

using horde::testing::config;
using horde::testing::Result;
using horde::testing::run_horde;

class CheckSampleState : public horde::testing::TempFolderTest {
 protected:
  CheckSampleState() : TempFolderTest("horde_check_sample") {}
  // A random-walk config in Lua whose TD demon's cumulant is `cumulant` (Lua source, on line 9).
  std::string lua_config(const std::string& cumulant) {
    const std::string path = (dir_ / "walk.lua").string();
    std::ofstream(path) << "return {\n"
                           "  environment = {type = \"random_walk\", states = 7},\n"
                           "  features = {tabular = {type = \"one_hot\", signal = \"state\", size = 9}},\n"
                           "  policies = {behaviour = {type = \"uniform\"}},\n"
                           "  demons = {\n"
                           "    horde.demon {\n"
                           "      name = \"v\",\n"
                           "      learner = {type = \"td\", alpha = 0.1},\n"
                           "      question = {target = \"behaviour\", gamma = 0.9, r = " << cumulant << "},\n"
                           "      answer = {behaviour = \"behaviour\", features = \"tabular\", lambda = 0},\n"
                           "    },\n"
                           "  },\n"
                           "  run = {steps = 100},\n"
                           "}\n";
    return path;
  }
};

TEST_F(CheckSampleState, MisspeltSignalInsideLuaIsALocatedErrorWithDidYouMean) {
  const std::string path = lua_config("function(s) return s.stat * 2 end");
  const Result r = run_horde("check " + path);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(path + ": error: on a sample state: Lua function at " + path +
                       ":9 (signal demons.v.question.r): unknown signal 'stat' (did you mean 'state'?)"),
            std::string::npos)
      << r.out;
}

TEST_F(CheckSampleState, LuaErrorIsReportedWithItsLine) {
  const std::string path = lua_config("function(s) return nil + 1 end");
  const Result r = run_horde("check " + path);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("Lua function at " + path + ":9 (signal demons.v.question.r): "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("attempt to perform arithmetic on a nil value"), std::string::npos) << r.out;
}

TEST_F(CheckSampleState, CorrectLuaFunctionPasses) {
  const Result r = run_horde("check " + lua_config("function(s) return s.state * 2 end"));
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find(": ok"), std::string::npos) << r.out;
}

TEST_F(CheckSampleState, LuaPolicyThatIsNoDistributionIsRefused) {
  Result r = run_horde("check " + config("baird.yaml") +
                       " '~policies.behaviour' '+policies.behaviour={lua: \"function(s) return {0.2, 0.3, 0.5} end\"}'");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("on a sample state: policy 'behaviour': Lua function at override #2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("returned 3 probabilities, expected 2 (one per action)"), std::string::npos) << r.out;
  r = run_horde("check " + config("baird.yaml") +
                " '~policies.behaviour' '+policies.behaviour={lua: \"function(s) return {0.2, 0.3} end\"}'");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("returned probabilities that are not a distribution (sum 0.500000)"), std::string::npos) << r.out;
}

}  // namespace
