#include "soccer/match.h"

#include <cmath>
#include <cstdio>

#include "soccer/team.h"

namespace horde::soccer {

GameResult play_game(const SimParams& params, const MatchSetup& setup, int i) {
  GameOptions options;
  options.team_size = setup.team_size;
  options.seed = setup.seed;
  options.game_index = setup.first_game + static_cast<std::uint64_t>(i);
  Game game(params, team_preset(setup.left), team_preset(setup.right), options);
  return game.play();
}

SeriesResult summarise(const std::vector<GameResult>& results) {
  SeriesResult r;
  double goals_for = 0, goals_against = 0;
  for (const GameResult& g : results) {
    const int d = g.difference();
    r.differences.push_back(d);
    if (d > 0) ++r.wins;
    else if (d == 0) ++r.draws;
    else ++r.losses;
    goals_for += g.goals[0];
    goals_against += g.goals[1];
  }
  const double n = static_cast<double>(results.size());
  if (n == 0) return r;
  double sum = 0;
  for (int d : r.differences) sum += d;
  r.mean_difference = sum / n;
  double ss = 0;
  for (int d : r.differences) ss += (d - r.mean_difference) * (d - r.mean_difference);
  r.sd_difference = n > 1 ? std::sqrt(ss / (n - 1)) : 0;
  r.mean_for = goals_for / n;
  r.mean_against = goals_against / n;
  return r;
}

SeriesResult play_series(const SimParams& params, const MatchSetup& setup) {
  std::vector<GameResult> results;
  results.reserve(static_cast<std::size_t>(setup.games));
  for (int i = 0; i < setup.games; ++i) results.push_back(play_game(params, setup, i));
  return summarise(results);
}

std::string format_series(const SeriesResult& r) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "W/D/L %d/%d/%d  goal difference %+.2f +- %.2f (goals %.2f : %.2f, %d games)", r.wins,
                r.draws, r.losses, r.mean_difference, r.sd_difference, r.mean_for, r.mean_against, r.games());
  return buf;
}

}  // namespace horde::soccer
