// The 20-character say message: what an agent tells its teammates (its pose, whether it is
// down, where it saw the ball and how long ago, its striker cost), packed into printable
// characters as the server allows, and the speaking schedule.
#pragma once

#include <array>
#include <string_view>

#include "soccer/vec2.h"

namespace horde::soccer {

// The content of one message (team frame of the sender's team).
struct Message {
  int sender = 1;               // uniform number 1..11
  Vec2 self_pos;                // sender's self-localised position
  double heading = 0;           // sender's heading
  bool fallen = false;          // sender is lying down
  Vec2 ball;                    // where the sender last saw the ball
  int ball_age_cycles = 0;      // how long ago (capped at kMaxBallAge)
  double striker_cost = 0;      // the sender's own striker cost, seconds (capped at kMaxCost)
};

inline constexpr int kMessageChars = 13;      // characters used by encode() (<= 20 allowed)
inline constexpr int kMaxBallAge = 63 * 3;    // ball age resolution: one vision period
inline constexpr double kMaxCost = 63.9;      // striker costs saturate here

// The characters of an encoded message (fixed size, no allocation).
struct EncodedMessage {
  std::array<char, 20> chars{};  // printable characters; only the first `size` are used
  int size = 0;                  // number of characters used
  // The used characters as text.
  std::string_view view() const { return {chars.data(), static_cast<std::size_t>(size)}; }
};

// Packs m into kMessageChars printable characters (positions to ~8 mm, cost to 1/64 s).
EncodedMessage encode_message(const Message& m);
// Unpacks; returns false for text that encode_message cannot have produced.
bool decode_message(std::string_view text, Message& out);

// The uniform number (1..team_size) that speaks at `cycle`, or 0 if nobody does
// (agent k speaks when cycle mod 2N == 2(k - 1); every listener hears one per 2 cycles).
int speaker_at(int cycle, int team_size, int hear_period_cycles);

}  // namespace horde::soccer
