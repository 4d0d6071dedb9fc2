#include "dsl/diagnostics.h"

#include <gtest/gtest.h>

namespace horde {
namespace {

TEST(Diagnostics, FormatsLocationPathMessageAndNotes) {
  Diagnostics diagnostics;
  diagnostics.error(SourceLocation::in_file("c.yaml", 7, 5), KeyPath().key("demons").index(3).key("answer").key("lamda"),
                    "unknown key 'lamda'")
      .suggest("lamda", {"behaviour", "lambda"})
      .note("included from base.yaml:3:10");
  diagnostics.error(SourceLocation::in_override(2, "run.sed=3"), KeyPath().key("run").key("sed"), "no such key");
  diagnostics.error(SourceLocation::in_lua("gen.lua", 12), "Lua error: boom");
  diagnostics.warning(SourceLocation::from_default(), KeyPath().key("run"), "just saying");
  EXPECT_EQ(diagnostics.error_count(), 3u);
  EXPECT_TRUE(diagnostics.has_errors());
  EXPECT_EQ(diagnostics.report(),
            "c.yaml:7:5: error: demons[3].answer.lamda: unknown key 'lamda'\n"
            "  note: did you mean 'lambda'?\n"
            "  note: included from base.yaml:3:10\n"
            "override #2 `run.sed=3`: error: run.sed: no such key\n"
            "gen.lua:12: error: Lua error: boom\n"
            "default: warning: run: just saying\n"
            "3 errors\n");
}

TEST(Diagnostics, EmptyReportWhenNothingWasFound) {
  Diagnostics diagnostics;
  EXPECT_FALSE(diagnostics.has_errors());
  EXPECT_EQ(diagnostics.report(), "");
  diagnostics.error(SourceLocation(), "no location");
  EXPECT_EQ(diagnostics.report(), "error: no location\n1 error\n");
}

TEST(SourceLocation, PrintsEachOrigin) {
  EXPECT_EQ(SourceLocation::in_file("a.yaml", 3, 9).str(), "a.yaml:3:9");
  EXPECT_EQ(SourceLocation::in_file("a.yaml", 0, 0).str(), "a.yaml");
  EXPECT_EQ(SourceLocation::in_lua("g.lua", 4).str(), "g.lua:4");
  EXPECT_EQ(SourceLocation::in_lua("g.lua", 4).provenance(), "g.lua:4 (lua)");
  EXPECT_EQ(SourceLocation::in_override(1, "x=1").str(), "override #1 `x=1`");
  EXPECT_EQ(SourceLocation::from_default().str(), "default");
}

}  // namespace
}  // namespace horde
