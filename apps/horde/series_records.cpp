#include "apps/horde/series_records.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace horde {

using soccer::GameRecord;

const char* const kGamesHeader = "game,opponent,goals_for,goals_against,goal_difference,result,cycles,striker_changes,decisions\n";

Tally tally(const std::vector<GameRecord>& games, std::size_t begin, std::size_t end) {
  std::vector<soccer::GameResult> results;
  results.reserve(end - begin);
  for (std::size_t k = begin; k < end; ++k) results.push_back(soccer::GameResult{{games[k].goals_for, games[k].goals_against}});
  return soccer::summarise(results);
}

namespace {

void write_tally(JsonWriter& json, const Tally& t) {
  json.field("games", t.games())
      .field("wins", t.wins)
      .field("draws", t.draws)
      .field("losses", t.losses)
      .field("mean_goal_difference", t.mean_difference)
      .field("sd_goal_difference", t.sd_difference)
      .field("mean_goals_for", t.mean_for)
      .field("mean_goals_against", t.mean_against);
}

}  // namespace

void write_series(JsonWriter& json, const std::vector<GameRecord>& games, std::size_t bin) {
  json.begin_object();
  write_tally(json, tally(games, 0, games.size()));
  json.key("bins").begin_array();
  for (std::size_t b = 0; b < games.size(); b += bin) {
    json.begin_object().field("first_game", static_cast<std::uint64_t>(b));
    write_tally(json, tally(games, b, std::min(games.size(), b + bin)));
    json.end_object();
  }
  json.end_array().end_object();
}


std::vector<GameRecord> read_games(const std::filesystem::path& file, std::size_t count) {
  std::ifstream in(file);
  std::vector<GameRecord> out;
  std::string line;
  std::getline(in, line);  // header
  while (out.size() < count && std::getline(in, line)) {
    std::istringstream row(line);
    GameRecord g;
    std::string field;
    std::vector<std::string> f;
    while (std::getline(row, field, ',')) f.push_back(field);
    if (f.size() != 9) throw std::runtime_error(file.string() + ": a row of " + std::to_string(f.size()) + " fields");
    g.game = std::stoull(f[0]);
    g.opponent = f[1];
    g.goals_for = std::stoi(f[2]);
    g.goals_against = std::stoi(f[3]);
    g.cycles = std::stoi(f[6]);
    g.striker_changes = std::stoi(f[7]);
    g.decisions = std::stoi(f[8]);
    out.push_back(g);
  }
  if (out.size() != count) throw std::runtime_error(file.string() + ": fewer games than the checkpoint counts");
  return out;
}

}  // namespace horde
