// PNG plots of run folders, drawn by gnuplot (Debian's gnuplot-nox, cairo PNG terminal): a
// soccer series' learning curve (goal difference and win rate per bin of games, the baseline
// on the same seeds beside it, several runs overlaid) and, for any other run, one metric of
// metrics.csv per demon over the steps.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace horde {

// What to draw.
struct PlotRequest {
  std::vector<std::filesystem::path> runs;  // run folders, overlaid
  std::filesystem::path out;                // the PNG to write
  std::size_t bin_games = 20;               // series: games per point
  std::string metric = "td_error";          // other runs: the metrics.csv metric
};

// Writes request.out; std::runtime_error naming the folder or file when a run cannot be read
// or gnuplot fails (or is missing: the message says how to install it).
void plot_runs(const PlotRequest& request);

// One curve per group of runs (a sweep's variant over its seeds): the mean and its 95 %
// confidence band, per bin of games for soccer series (goal difference), per episode
// otherwise (episode length, from episodes.csv). Errors as plot_runs.
struct CurveGroup {
  std::string name;                            // the legend
  std::vector<std::filesystem::path> runs;     // its run folders
};
void plot_groups(const std::vector<CurveGroup>& groups, const std::filesystem::path& out, std::size_t bin_games);

// The games per bin a series folder's summary.json names (20 when it names none).
std::size_t bin_games_of(const std::filesystem::path& run);

}  // namespace horde
