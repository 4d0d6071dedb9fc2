#include "apps/horde/series_records.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace horde {

using soccer::GameRecord;

const char* const kGamesHeader = "game,opponent,goals_for,goals_against,goal_difference,result,cycles,striker_changes,decisions\n";

std::string games_row(const GameRecord& g) {
  std::ostringstream row;
  row << g.game << ',' << g.opponent << ',' << g.goals_for << ',' << g.goals_against << ',' << g.difference() << ','
      << g.result() << ',' << g.cycles << ',' << g.striker_changes << ',' << g.decisions;
  return row.str();
}

Tally tally(const std::vector<GameRecord>& games, std::size_t begin, std::size_t end) {
  std::vector<soccer::GameResult> results;
  results.reserve(end - begin);
  for (std::size_t k = begin; k < end; ++k) results.push_back(soccer::GameResult{{games[k].goals_for, games[k].goals_against}});
  return soccer::summarise(results);
}

namespace {

void add_tally(Json& json, const Tally& t) {
  json["games"] = t.games();
  json["wins"] = t.wins;
  json["draws"] = t.draws;
  json["losses"] = t.losses;
  json["mean_goal_difference"] = t.mean_difference;
  json["sd_goal_difference"] = t.sd_difference;
  json["mean_goals_for"] = t.mean_for;
  json["mean_goals_against"] = t.mean_against;
}

}  // namespace

Json series_json(const std::vector<GameRecord>& games, std::size_t bin) {
  Json json = Json::object();
  add_tally(json, tally(games, 0, games.size()));
  Json bins = Json::array();
  for (std::size_t b = 0; b < games.size(); b += bin) {
    Json one = {{"first_game", b}};
    add_tally(one, tally(games, b, std::min(games.size(), b + bin)));
    bins.push_back(std::move(one));
  }
  json["bins"] = std::move(bins);
  return json;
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
