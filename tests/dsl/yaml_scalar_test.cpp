#include "dsl/yaml_scalar.h"

#include <gtest/gtest.h>

#include <cmath>

namespace horde {
namespace {

TEST(YamlScalar, ResolvesPlainScalarsByTheCoreSchema) {
  EXPECT_TRUE(resolve_plain_scalar("~", {}).is_null());
  EXPECT_TRUE(resolve_plain_scalar("null", {}).is_null());
  EXPECT_TRUE(resolve_plain_scalar("true", {}).as_bool());
  EXPECT_FALSE(resolve_plain_scalar("False", {}).as_bool());
  EXPECT_EQ(resolve_plain_scalar("42", {}).as_int(), 42);
  EXPECT_EQ(resolve_plain_scalar("-7", {}).as_int(), -7);
  EXPECT_EQ(resolve_plain_scalar("0x1F", {}).as_int(), 31);
  EXPECT_EQ(resolve_plain_scalar("0o17", {}).as_int(), 15);
  EXPECT_TRUE(resolve_plain_scalar("0.5", {}).is_real());
  EXPECT_DOUBLE_EQ(resolve_plain_scalar("1e-3", {}).as_number(), 1e-3);
  EXPECT_DOUBLE_EQ(resolve_plain_scalar(".5", {}).as_number(), 0.5);
  EXPECT_DOUBLE_EQ(resolve_plain_scalar("+2.", {}).as_number(), 2.0);
  EXPECT_TRUE(std::isinf(resolve_plain_scalar("-.inf", {}).as_number()));
  EXPECT_TRUE(std::isnan(resolve_plain_scalar(".nan", {}).as_number()));
  // YAML 1.1 booleans are strings in YAML 1.2.
  EXPECT_EQ(resolve_plain_scalar("yes", {}).as_string(), "yes");
  EXPECT_EQ(resolve_plain_scalar("1.2.3", {}).as_string(), "1.2.3");
  EXPECT_EQ(resolve_plain_scalar("ball.x", {}).as_string(), "ball.x");
  // Too large for an int64: a real.
  EXPECT_TRUE(resolve_plain_scalar("99999999999999999999", {}).is_real());
}

TEST(YamlScalar, FormatsRealsShortestAndRecognisably) {
  EXPECT_EQ(format_real(0.1), "0.1");
  EXPECT_EQ(format_real(1.0), "1.0");
  EXPECT_EQ(format_real(-3.0), "-3.0");
  EXPECT_EQ(format_real(1e-5), "1.0e-05");
  EXPECT_EQ(format_real(2.5e-8), "2.5e-08");
  EXPECT_EQ(format_real(1e300), "1.0e+300");
  EXPECT_EQ(format_real(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(format_real(INFINITY), ".inf");
  EXPECT_EQ(format_real(-INFINITY), "-.inf");
  EXPECT_EQ(format_real(NAN), ".nan");
  for (double x : {0.1, 1.0 / 3.0, 1e-5, 123456.789, 5e-324}) {
    EXPECT_EQ(resolve_plain_scalar(format_real(x), {}).as_number(), x);
  }
}

TEST(YamlScalar, QuotesOnlyWhenAPlainStringWouldBeMisread) {
  EXPECT_EQ(quote_string("td"), "td");
  EXPECT_EQ(quote_string("ball.x"), "ball.x");
  EXPECT_EQ(quote_string("runs/out"), "runs/out");
  EXPECT_EQ(quote_string("sensor1/g2/left"), "sensor1/g2/left");
  EXPECT_EQ(quote_string(""), "\"\"");
  EXPECT_EQ(quote_string("true"), "\"true\"");
  EXPECT_EQ(quote_string("yes"), "\"yes\"");
  EXPECT_EQ(quote_string("0.5"), "\"0.5\"");
  EXPECT_EQ(quote_string("null"), "\"null\"");
  EXPECT_EQ(quote_string("a: b"), "\"a: b\"");
  EXPECT_EQ(quote_string("-x"), "\"-x\"");
  EXPECT_EQ(quote_string("function(s) return s.x end"), "function(s) return s.x end");
  EXPECT_EQ(quote_string("say \"hi\"\n"), "\"say \\\"hi\\\"\\n\"");
}

}  // namespace
}  // namespace horde
