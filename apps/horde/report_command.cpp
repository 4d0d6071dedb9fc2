// horde report DIR [DIR ...] [--out DIR]: the comparison table (comparison.h) of sweep or run
// folders, printed and written as report.md and report.csv into --out, else the first input
// when it is a sweep folder, else the working folder.
#include <fstream>
#include <iostream>

#include "apps/horde/commands.h"
#include "apps/horde/comparison.h"
#include "apps/horde/sweep_folder.h"

namespace horde {
namespace fs = std::filesystem;

int report_command(const CommandLine& c) {
  std::vector<fs::path> inputs(c.positional.begin(), c.positional.end());
  const Comparison comparison = compare_folders(inputs);
  const fs::path out = !c.out.empty() ? fs::path(c.out) : is_sweep_folder(inputs[0]) ? inputs[0] : fs::path(".");
  fs::create_directories(out);
  const std::string markdown = comparison_markdown(comparison);
  std::ofstream(out / "report.md") << markdown;
  std::ofstream(out / "report.csv") << comparison_csv(comparison);
  std::cout << markdown << "\nreport: " << (out / "report.md").string() << ", " << (out / "report.csv").string() << "\n";
  return 0;
}

}  // namespace horde
