// horde sweep (and horde run -m): plan the cells, check every variant's config, then run
// the cells N at a time into one sweep folder (sweep_folder.h), index each as it ends
// (results_index.h) and finish with the report; or, with --emit, only write the cell list.
#include <unistd.h>

#include <fstream>
#include <iostream>
#include <thread>

#include "apps/horde/cell_pool.h"
#include "apps/horde/commands.h"
#include "apps/horde/comparison.h"
#include "apps/horde/load_horde.h"
#include "apps/horde/results_index.h"
#include "apps/horde/sweep_file.h"
#include "apps/horde/sweep_folder.h"

namespace horde {
namespace fs = std::filesystem;
namespace {

// The plan of a sweep file (with any command-line overrides for every cell) or of -m overrides.
std::optional<SweepPlan> make_plan(const CommandLine& c, Diagnostics& diagnostics) {
  const std::string& path = c.positional[0];
  if (c.multirun || !is_sweep_file(path)) return plan_from_command_line(path, c.overrides, diagnostics);
  std::optional<SweepPlan> plan = load_sweep_file(path, diagnostics);
  for (std::size_t k = 0; plan && k < c.overrides.size(); ++k)
    plan->common.push_back({c.overrides[k], SourceLocation::in_override(static_cast<int>(k) + 1, c.overrides[k])});
  return plan;
}

// The last non-empty line of a cell's log (why it failed).
std::string last_line(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

// Prints the report of `folder` and writes report.md and report.csv into it.
void report_sweep(const fs::path& folder) {
  try {
    const Comparison comparison = compare_folders({folder});
    const std::string markdown = comparison_markdown(comparison);
    std::ofstream(folder / "report.md") << markdown;
    std::ofstream(folder / "report.csv") << comparison_csv(comparison);
    std::cout << "\n" << markdown << "\nreport: " << (folder / "report.md").string() << ", " << (folder / "report.csv").string() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "horde: no report: " << e.what() << "\n";
  }
}

// Runs the cells of `folder` that are not done; the exit status.
int run_sweep(const fs::path& folder, std::size_t jobs) {
  const SweepRecord record = read_sweep(folder);
  const std::vector<ManifestCell> manifest = read_manifest(folder / "cells.jsonl");
  std::vector<std::string> statuses;
  std::vector<ManifestCell> todo;
  for (const ManifestCell& m : manifest) {
    statuses.push_back(run_folder_status(folder / m.cell.folder));
    if (statuses.back() != "done") todo.push_back(m);
  }
  std::cout << "sweep " << record.name << ": " << manifest.size() << " cells (" << record.variants.size() << " variants x "
            << manifest.size() / std::max<std::size_t>(1, record.variants.size()) << " seeds), " << todo.size()
            << " to run, " << jobs << " at a time\nsweep folder: " << folder.string() << "\n" << std::flush;
  ResultsIndex index(folder / "index.sqlite");
  std::size_t ended = 0, failed = 0;
  auto started = [&](const ManifestCell& m) {
    statuses[m.cell.index] = "running";
    write_cell_statuses(folder, record.cells, statuses);
  };
  auto finished = [&](const ManifestCell& m, const CellOutcome& outcome) {
    statuses[m.cell.index] = outcome.status;
    write_cell_statuses(folder, record.cells, statuses);
    index.record(cell_row(record, m.cell, outcome.status));
    if (outcome.status == "interrupted") return;
    ++ended;
    const std::string what = m.cell.variant + ", seed " + std::to_string(m.cell.seed);
    if (outcome.status == "done") {
      std::cout << "[" << ended << "/" << todo.size() << "] done: " << what << "\n" << std::flush;
      return;
    }
    ++failed;
    const fs::path log = folder / "logs" / (std::to_string(m.cell.index) + ".log");
    std::cerr << "[" << ended << "/" << todo.size() << "] " << outcome.status << " (" << outcome.exit_code << "): " << what
              << ": " << last_line(log) << "\n  log: " << log.string() << "\n" << std::flush;
  };
  if (!run_cells(todo, jobs, finished, started)) {
    std::size_t left = 0;
    for (const auto& s : statuses) left += s != "done" ? 1 : 0;
    std::cerr << "sweep interrupted: " << left << " of " << manifest.size()
              << " cells not done; resume with: horde sweep --resume " << folder.string() << "\n";
    return 130;
  }
  report_sweep(folder);
  if (failed) std::cerr << "horde: " << failed << " of " << todo.size() << " cells failed\n";
  return failed ? 1 : 0;
}

std::size_t default_jobs() { return std::max(1u, std::thread::hardware_concurrency()); }

}  // namespace

int sweep_command(const CommandLine& c) {
  const std::size_t jobs = c.jobs.value_or(default_jobs());
  if (!c.resume.empty()) {
    if (!is_sweep_folder(c.resume)) throw UsageError(c.resume + ": not a sweep folder (no sweep.json)");
    return run_sweep(c.resume, jobs);
  }
  Diagnostics diagnostics;
  std::optional<SweepPlan> plan = make_plan(c, diagnostics);
  if (plan) validate_plan(*plan, diagnostics);
  if (diagnostics.has_errors()) {
    std::cerr << diagnostics.report();
    return 2;
  }
  const std::vector<SweepCell> cells = plan_cells(*plan);
  const fs::path folder = create_sweep_folder(c.out, plan->name);
  write_sweep(folder, *plan, cells, quoted_command(c.args));
  if (!c.emit.empty()) {
    fs::copy_file(folder / "cells.jsonl", c.emit, fs::copy_options::overwrite_existing);
    std::cout << cells.size() << " cells written to " << c.emit << " (sweep folder " << folder.string()
              << ")\nrun each with: horde run-cell " << c.emit << " --index I   (I = 0.." << cells.size() - 1
              << "), then: horde report " << folder.string() << "\n";
    return 0;
  }
  return run_sweep(folder, jobs);
}

}  // namespace horde
