#include "dsl/key_path.h"

#include <gtest/gtest.h>

namespace horde {
namespace {

TEST(KeyPath, PrintsKeysIndicesAndBracketedKeys) {
  EXPECT_EQ(KeyPath().key("demons").index(3).key("answer").key("lambda").str(), "demons[3].answer.lambda");
  EXPECT_EQ(KeyPath().key("demons").key("role").key("answer").str(), "demons.role.answer");
  EXPECT_EQ(KeyPath().key("signals").key("ball.x").str(), "signals[ball.x]");
  EXPECT_EQ(KeyPath().key("a").key("12").str(), "a.12");
  EXPECT_EQ(KeyPath().str(), "");
  EXPECT_EQ(KeyPath().key("a").key("b").parent().str(), "a");
}

TEST(KeyPath, ParsesWhatItPrints) {
  std::string error;
  for (const char* text : {"demons[2].answer.lambda", "demons.role.answer.lambda", "signals[ball.x]", "run.seed",
                           "a[0][1].b", "x"}) {
    auto path = KeyPath::parse(text, &error);
    ASSERT_TRUE(path) << text << ": " << error;
    EXPECT_EQ(path->str(), text);
  }
  auto path = KeyPath::parse("demons[2].answer", &error);
  ASSERT_TRUE(path);
  ASSERT_EQ(path->size(), 3u);
  EXPECT_TRUE(path->segments()[1].is_index);
  EXPECT_EQ(path->segments()[1].index, 2u);
  auto named = KeyPath::parse("demons[pred/g0.9]", &error);
  ASSERT_TRUE(named);
  EXPECT_FALSE(named->segments()[1].is_index);
  EXPECT_EQ(named->segments()[1].key, "pred/g0.9");
}

TEST(KeyPath, RejectsMalformedPaths) {
  std::string error;
  EXPECT_FALSE(KeyPath::parse("", &error));
  EXPECT_EQ(error, "empty key in key path ''");
  EXPECT_FALSE(KeyPath::parse("a..b", &error));
  EXPECT_EQ(error, "empty key in key path 'a..b'");
  EXPECT_FALSE(KeyPath::parse("a.", &error));
  EXPECT_FALSE(KeyPath::parse("a[1", &error));
  EXPECT_EQ(error, "unclosed '[' in key path 'a[1'");
  EXPECT_FALSE(KeyPath::parse("a[]", &error));
  EXPECT_FALSE(KeyPath::parse("a[1]b", &error));
  EXPECT_EQ(error, "expected '.' or '[' after ']' in key path 'a[1]b'");
}

}  // namespace
}  // namespace horde
