// horde report DIR [DIR ...] [--out DIR]: the comparison table (comparison.h) of sweep or run
// folders, printed and written as report.md and report.csv, and each variant's learning curve
// over its seeds as curves.png, into --out, else the first input when it is a sweep folder,
// else the working folder.
#include <fstream>
#include <iostream>

#include "apps/horde/commands.h"
#include "apps/horde/comparison.h"
#include "apps/horde/plots.h"
#include "apps/horde/sweep_folder.h"

namespace horde {
namespace fs = std::filesystem;

namespace {

// curves.png: each variant's learning curve, mean and 95 % band over its seeds. A failure to
// draw is a warning: the table stands.
void write_curves(const Comparison& comparison, const fs::path& out) {
  std::vector<CurveGroup> groups;
  for (const VariantRuns& v : comparison.runs) groups.push_back({v.variant, v.folders});
  if (groups.empty()) return;
  try {
    plot_groups(groups, out / "curves.png", bin_games_of(groups.front().runs.front()));
    std::cout << "curves: " << (out / "curves.png").string() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "horde: warning: no learning curves: " << e.what() << "\n";
  }
}

}  // namespace

int report_command(const CommandLine& c) {
  std::vector<fs::path> inputs(c.positional.begin(), c.positional.end());
  const Comparison comparison = compare_folders(inputs);
  const fs::path out = !c.out.empty() ? fs::path(c.out) : is_sweep_folder(inputs[0]) ? inputs[0] : fs::path(".");
  fs::create_directories(out);
  const std::string markdown = comparison_markdown(comparison);
  std::ofstream(out / "report.md") << markdown;
  std::ofstream(out / "report.csv") << comparison_csv(comparison);
  std::cout << markdown << "\nreport: " << (out / "report.md").string() << ", " << (out / "report.csv").string() << "\n";
  write_curves(comparison, out);
  return 0;
}

}  // namespace horde
