// horde plot RUN_DIR... [--out FILE.png] [--metric NAME]: learning curves of run folders as a
// PNG (apps/horde/plots.h): a soccer series' goal difference and win rate per bin of games
// beside its baseline, or one metric of metrics.csv per demon; several folders overlaid.
#include <iostream>

#include "apps/horde/commands.h"
#include "apps/horde/plots.h"

namespace horde {

int plot_command(const CommandLine& c) {
  PlotRequest r;
  for (const auto& folder : c.positional) r.runs.emplace_back(folder);
  r.out = !c.out.empty() ? std::filesystem::path(c.out)
          : r.runs.size() == 1 ? r.runs.front() / "learning_curve.png"
                               : std::filesystem::path("learning_curves.png");
  if (!c.metric.empty()) r.metric = c.metric;
  r.bin_games = bin_games_of(r.runs.front());
  plot_runs(r);
  std::cout << "plot: " << r.out.string() << "\n";
  return 0;
}

}  // namespace horde
