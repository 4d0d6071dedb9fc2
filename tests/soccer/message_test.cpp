// The 20-character say message and the speaking schedule.
#include <gtest/gtest.h>

#include <string>

#include "soccer/message.h"

namespace horde::soccer {
namespace {

TEST(Message, FitsTwentyPrintableCharactersAndRoundTrips) {
  Message m;
  m.sender = 7;
  m.self_pos = {-12.345, 6.789};
  m.heading = -2.5;
  m.fallen = true;
  m.ball = {14.9, -9.95};
  m.ball_age_cycles = 31;
  m.striker_cost = 4.321;
  const EncodedMessage e = encode_message(m);
  EXPECT_EQ(e.size, kMessageChars);
  EXPECT_LE(e.size, 20);
  for (char c : e.view()) EXPECT_TRUE(std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '-') << c;
  Message back;
  ASSERT_TRUE(decode_message(e.view(), back));
  EXPECT_EQ(back.sender, 7);
  EXPECT_TRUE(back.fallen);
  EXPECT_NEAR(back.self_pos.x, m.self_pos.x, 32.0 / 4096);
  EXPECT_NEAR(back.self_pos.y, m.self_pos.y, 32.0 / 4096);
  EXPECT_NEAR(back.ball.x, m.ball.x, 32.0 / 4096);
  EXPECT_NEAR(back.ball.y, m.ball.y, 32.0 / 4096);
  EXPECT_NEAR(back.heading, m.heading, 2 * kPi / 64);
  EXPECT_EQ(back.ball_age_cycles, 30);  // one vision period resolution
  EXPECT_NEAR(back.striker_cost, m.striker_cost, 1.0 / 64);
}

TEST(Message, RejectsForeignText) {
  Message out;
  EXPECT_FALSE(decode_message("hello", out));
  EXPECT_FALSE(decode_message("(say hi there)", out));
  EXPECT_FALSE(decode_message("AAAAAAAAAAAA*", out));
}

TEST(Message, SaturatesLargeValues) {
  Message m;
  m.striker_cost = 1e9;
  m.ball_age_cycles = 100000;
  m.self_pos = {100, -100};
  Message back;
  ASSERT_TRUE(decode_message(encode_message(m).view(), back));
  EXPECT_NEAR(back.striker_cost, 64 - 1.0 / 64, 1e-9);
  EXPECT_EQ(back.ball_age_cycles, kMaxBallAge);
  EXPECT_NEAR(back.self_pos.x, 16 - 32.0 / 4096, 1e-9);
  EXPECT_NEAR(back.self_pos.y, -16, 1e-9);
}

TEST(SpeakingSchedule, AgentKSpeaksWhenCycleModTwoNIsTwoKMinusTwo) {
  // N = 3: agent 1 at 0, 6, 12; agent 2 at 2, 8; agent 3 at 4, 10; odd cycles silent.
  EXPECT_EQ(speaker_at(0, 3, 2), 1);
  EXPECT_EQ(speaker_at(2, 3, 2), 2);
  EXPECT_EQ(speaker_at(4, 3, 2), 3);
  EXPECT_EQ(speaker_at(6, 3, 2), 1);
  EXPECT_EQ(speaker_at(10, 3, 2), 3);
  EXPECT_EQ(speaker_at(1, 3, 2), 0);
  EXPECT_EQ(speaker_at(7, 3, 2), 0);
  EXPECT_EQ(speaker_at(2 * (11 - 1), 11, 2), 11);
  EXPECT_EQ(speaker_at(22, 11, 2), 1);
}

}  // namespace
}  // namespace horde::soccer
