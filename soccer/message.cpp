#include "soccer/message.h"

#include <cmath>

#include "soccer/vec2.h"

namespace horde::soccer {
namespace {

// 64 characters the server accepts in say messages (no space, no parentheses).
constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+-";
constexpr double kCoordinateRange = 16.0;  // coordinates in [-16, 16)
constexpr int kCoordinateSteps = 4096;     // 12 bits

int char_value(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return 26 + c - 'a';
  if (c >= '0' && c <= '9') return 52 + c - '0';
  if (c == '+') return 62;
  if (c == '-') return 63;
  return -1;
}

int quantise(double v, double lo, double hi, int steps) {
  const double t = (v - lo) / (hi - lo) * steps;
  const long q = std::lround(std::floor(t + 0.5));
  return static_cast<int>(q < 0 ? 0 : (q >= steps ? steps - 1 : q));
}

double dequantise(int q, double lo, double hi, int steps) { return lo + (hi - lo) * q / steps; }

struct Writer {
  EncodedMessage& out;
  void put(int value, int chars) {  // big-endian 6-bit digits
    for (int i = chars - 1; i >= 0; --i) out.chars[out.size++] = kAlphabet[(value >> (6 * i)) & 63];
  }
};

struct Reader {
  std::string_view text;
  std::size_t at = 0;
  bool ok = true;
  int get(int chars) {
    int value = 0;
    for (int i = 0; i < chars; ++i) {
      const int v = at < text.size() ? char_value(text[at]) : -1;
      ++at;
      if (v < 0) ok = false;
      value = (value << 6) | (v < 0 ? 0 : v);
    }
    return value;
  }
};

}  // namespace

EncodedMessage encode_message(const Message& m) {
  EncodedMessage out;
  Writer w{out};
  w.put(((m.sender - 1) & 15) << 1 | (m.fallen ? 1 : 0), 1);
  w.put(quantise(m.self_pos.x, -kCoordinateRange, kCoordinateRange, kCoordinateSteps), 2);
  w.put(quantise(m.self_pos.y, -kCoordinateRange, kCoordinateRange, kCoordinateSteps), 2);
  w.put(quantise(wrap_angle(m.heading), -kPi, kPi, 64) & 63, 1);
  w.put(quantise(m.ball.x, -kCoordinateRange, kCoordinateRange, kCoordinateSteps), 2);
  w.put(quantise(m.ball.y, -kCoordinateRange, kCoordinateRange, kCoordinateSteps), 2);
  const int age = m.ball_age_cycles < 0 ? 0 : (m.ball_age_cycles > kMaxBallAge ? kMaxBallAge : m.ball_age_cycles);
  w.put(age / 3, 1);
  w.put(quantise(m.striker_cost, 0, 64, 4096), 2);
  return out;
}

bool decode_message(std::string_view text, Message& out) {
  if (text.size() != static_cast<std::size_t>(kMessageChars)) return false;
  Reader r{text};
  const int head = r.get(1);
  out.sender = (head >> 1) + 1;
  out.fallen = (head & 1) != 0;
  out.self_pos.x = dequantise(r.get(2), -kCoordinateRange, kCoordinateRange, kCoordinateSteps);
  out.self_pos.y = dequantise(r.get(2), -kCoordinateRange, kCoordinateRange, kCoordinateSteps);
  out.heading = dequantise(r.get(1), -kPi, kPi, 64);
  out.ball.x = dequantise(r.get(2), -kCoordinateRange, kCoordinateRange, kCoordinateSteps);
  out.ball.y = dequantise(r.get(2), -kCoordinateRange, kCoordinateRange, kCoordinateSteps);
  out.ball_age_cycles = r.get(1) * 3;
  out.striker_cost = dequantise(r.get(2), 0, 64, 4096);
  return r.ok && out.sender <= 11;
}

int speaker_at(int cycle, int team_size, int hear_period_cycles) {
  const int slot_length = hear_period_cycles;
  const int round = slot_length * team_size;
  const int phase = cycle % round;
  if (phase % slot_length != 0) return 0;
  return phase / slot_length + 1;
}

}  // namespace horde::soccer
