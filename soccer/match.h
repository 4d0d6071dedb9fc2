// Playing series of games between two teams: the C++ entry point of the match program, the
// calibration and the benchmarks. Games of a series differ only in their game index, so a
// series is reproducible from (seed, first game, count).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "soccer/game.h"
#include "soccer/params.h"

namespace horde::soccer {

// Who plays whom, how often.
struct MatchSetup {
  std::string left = "hand_tuned";   // team preset of the left (our) side
  std::string right = "marker";      // team preset of the right side
  int team_size = 5;                 // players per side
  int games = 100;                   // games in the series
  std::uint64_t seed = 1;            // run seed
  std::uint64_t first_game = 0;      // game index of the first game
};

// Outcome of a series from the left team's view.
struct SeriesResult {
  int wins = 0, draws = 0, losses = 0;   // counts
  double mean_difference = 0;            // mean goal difference per game
  double sd_difference = 0;              // its sample standard deviation
  double mean_for = 0, mean_against = 0; // mean goals scored and conceded
  std::vector<int> differences;          // per game
  // Games played.
  int games() const { return wins + draws + losses; }
};

// Plays one game of the series (index setup.first_game + i).
GameResult play_game(const SimParams& params, const MatchSetup& setup, int i);
// Plays the whole series.
SeriesResult play_series(const SimParams& params, const MatchSetup& setup);
// Summary statistics of a list of goal differences (and goals for/against if given).
SeriesResult summarise(const std::vector<GameResult>& results);
// One line: "W/D/L 12/5/3  goal difference +0.45 +- 1.02 (goals 1.20 : 0.75, 20 games)".
std::string format_series(const SeriesResult& r);

}  // namespace horde::soccer
