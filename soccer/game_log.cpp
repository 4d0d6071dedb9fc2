#include "soccer/game_log.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "soccer/game.h"

namespace horde::soccer {
namespace {

void append_number(std::string& out, double v, int decimals) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  out += buf;
}

void append_string(std::string& out, const std::string& s) {
  out += '"';
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) >= 0x20) out += c;
  }
  out += '"';
}

}  // namespace

LoggedFrame capture_frame(const Game& game) {
  const GameState& s = game.state();
  LoggedFrame f;
  f.cycle = s.cycle;
  f.mode = game.referee().mode;
  f.score = game.referee().score;
  f.ball_x = static_cast<float>(s.ball.pos.x);
  f.ball_y = static_cast<float>(s.ball.pos.y);
  for (Side side : {Side::kLeft, Side::kRight}) {
    for (int k = 0; k < s.team_size; ++k) {
      const int g = player_index(side, k);
      const PlayerBody& b = s.bodies[g];
      LoggedPlayer& p = f.players[g];
      p.x = static_cast<float>(b.pos.x);
      p.y = static_cast<float>(b.pos.y);
      p.heading = static_cast<float>(b.heading);
      p.role = game.control(g).role;
      p.fallen = b.fallen();
      const Vec2 t = to_world_frame(side, game.control(g).target);
      p.target_x = static_cast<float>(t.x);
      p.target_y = static_cast<float>(t.y);
    }
  }
  return f;
}

void GameLog::begin(const Game& game) {
  const SimParams& p = game.params();
  meta_.left_team = game.team(Side::kLeft).name;
  meta_.right_team = game.team(Side::kRight).name;
  meta_.team_size = game.state().team_size;
  meta_.length = p.field.length;
  meta_.width = p.field.width;
  meta_.goal_width = p.field.goal_width;
  meta_.penalty_depth = p.field.penalty_depth;
  meta_.penalty_width = p.field.penalty_width;
  meta_.centre_circle = p.field.centre_circle_radius;
  meta_.player_radius = p.player.radius;
  meta_.ball_radius = p.ball.radius;
  meta_.cycle_seconds = p.clock.cycle_seconds;
  frames_.clear();
  frames_.push_back(capture_frame(game));
}

void GameLog::record(const Game& game) { frames_.push_back(capture_frame(game)); }

std::string GameLog::to_json() const {
  std::string out;
  out.reserve(256 + frames_.size() * (40 + 2 * meta_.team_size * 48));
  out += "{\"meta\":{\"left\":";
  append_string(out, meta_.left_team);
  out += ",\"right\":";
  append_string(out, meta_.right_team);
  out += ",\"team_size\":" + std::to_string(meta_.team_size);
  const std::pair<const char*, double> numbers[] = {
      {"length", meta_.length},           {"width", meta_.width},
      {"goal_width", meta_.goal_width},   {"penalty_depth", meta_.penalty_depth},
      {"penalty_width", meta_.penalty_width}, {"centre_circle", meta_.centre_circle},
      {"player_radius", meta_.player_radius}, {"ball_radius", meta_.ball_radius},
      {"cycle_seconds", meta_.cycle_seconds}};
  for (const auto& [name, value] : numbers) {
    out += ",\"";
    out += name;
    out += "\":";
    append_number(out, value, 4);
  }
  out += ",\"roles\":[";
  for (int r = 0; r < kRoleCount; ++r) {
    if (r) out += ',';
    append_string(out, std::string(role_name(static_cast<Role>(r))));
  }
  out += "],\"modes\":[";
  for (int m = 0; m <= static_cast<int>(PlayMode::kGameOver); ++m) {
    if (m) out += ',';
    append_string(out, play_mode_name(static_cast<PlayMode>(m)));
  }
  out += "]},\"frames\":[";
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    const LoggedFrame& f = frames_[i];
    if (i) out += ',';
    out += '[' + std::to_string(f.cycle) + ',' + std::to_string(static_cast<int>(f.mode)) + ',' +
           std::to_string(f.score[0]) + ',' + std::to_string(f.score[1]) + ',';
    append_number(out, f.ball_x, 3);
    out += ',';
    append_number(out, f.ball_y, 3);
    out += ",[";
    bool first = true;
    for (Side side : {Side::kLeft, Side::kRight}) {
      for (int k = 0; k < meta_.team_size; ++k) {
        const LoggedPlayer& p = f.players[player_index(side, k)];
        if (!first) out += ',';
        first = false;
        out += '[';
        append_number(out, p.x, 3);
        out += ',';
        append_number(out, p.y, 3);
        out += ',';
        append_number(out, p.heading, 3);
        out += ',' + std::to_string(static_cast<int>(p.role)) + ',' + (p.fallen ? "1" : "0") + ',';
        append_number(out, p.target_x, 2);
        out += ',';
        append_number(out, p.target_y, 2);
        out += ']';
      }
    }
    out += "]]";
  }
  out += "]}";
  return out;
}

void GameLog::write_json(const std::string& path) const {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write game log " + path);
  out << to_json();
  if (!out) throw std::runtime_error("error writing game log " + path);
}

}  // namespace horde::soccer
