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
#include "apps/horde/interrupt.h"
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

// One pass over a sweep folder: runs the cells that are not done, keeps status.json and the
// index up to date as they start and end, prints each ending.
class SweepRun {
 public:
  explicit SweepRun(const fs::path& folder)
      : folder_(folder), record_(read_sweep(folder)), manifest_(read_manifest(folder / "cells.jsonl")),
        index_(folder / "index.sqlite") {
    for (const ManifestCell& m : manifest_) {
      statuses_.push_back(run_folder_status(folder / m.cell.folder));
      if (statuses_.back() != "done") todo_.push_back(m);
    }
  }

  // Runs what is left; the exit status (130 when interrupted).
  int run(std::size_t jobs) {
    std::cout << "sweep " << record_.name << ": " << manifest_.size() << " cells (" << record_.variants.size()
              << " variants x " << manifest_.size() / std::max<std::size_t>(1, record_.variants.size()) << " seeds), "
              << todo_.size() << " to run, " << jobs << " at a time\nsweep folder: " << folder_.string() << "\n"
              << std::flush;
    const bool complete = run_cells(
        todo_, jobs, [this](const ManifestCell& m, const CellOutcome& o) { finished(m, o); },
        [this](const ManifestCell& m) { set_status(m, "running"); });
    if (!complete) {
      std::size_t left = 0;
      for (const auto& s : statuses_) left += s != "done" ? 1 : 0;
      std::cerr << "sweep interrupted: " << left << " of " << manifest_.size()
                << " cells not done; resume with: horde sweep --resume " << folder_.string() << "\n";
      return 130;
    }
    report_sweep(folder_);
    if (failed_) std::cerr << "horde: " << failed_ << " of " << todo_.size() << " cells failed\n";
    return failed_ ? 1 : 0;
  }

 private:
  // Records a cell's status in status.json.
  void set_status(const ManifestCell& m, const std::string& status) {
    statuses_[m.cell.index] = status;
    write_cell_statuses(folder_, record_.cells, statuses_);
  }

  // A cell ended: status, index row and a line (failures on stderr, with the log's last line).
  void finished(const ManifestCell& m, const CellOutcome& outcome) {
    set_status(m, outcome.status);
    index_.record(cell_row(record_, m.cell, outcome.status));
    if (outcome.status == "interrupted" && interrupted) return;  // the sweep is stopping: it says so once
    std::string counter = "[";
    counter += std::to_string(++ended_) + "/" + std::to_string(todo_.size()) + "] ";
    const std::string what = m.cell.variant + ", seed " + std::to_string(m.cell.seed);
    if (outcome.status == "done") {
      std::cout << counter << "done: " << what << "\n" << std::flush;
      return;
    }
    ++failed_;
    const fs::path log = folder_ / "logs" / (std::to_string(m.cell.index) + ".log");
    std::cerr << counter << outcome.status << " (" << outcome.exit_code << "): " << what << ": " << last_line(log)
              << "\n  log: " << log.string() << "\n" << std::flush;
  }

  fs::path folder_;
  SweepRecord record_;
  std::vector<ManifestCell> manifest_;
  ResultsIndex index_;
  std::vector<std::string> statuses_;  // per cell, as in status.json
  std::vector<ManifestCell> todo_;     // the cells this pass runs
  std::size_t ended_ = 0, failed_ = 0;
};

std::size_t default_jobs() { return std::max(1u, std::thread::hardware_concurrency()); }

}  // namespace

int sweep_command(const CommandLine& c) {
  const std::size_t jobs = c.jobs.value_or(default_jobs());
  if (!c.resume.empty()) {
    if (!is_sweep_folder(c.resume)) throw UsageError(c.resume + ": not a sweep folder (no sweep.json)");
    return SweepRun(c.resume).run(jobs);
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
    std::error_code same_error;
    if (!fs::equivalent(folder / "cells.jsonl", c.emit, same_error))  // --emit may name the folder's own list
      fs::copy_file(folder / "cells.jsonl", c.emit, fs::copy_options::overwrite_existing);
    std::cout << cells.size() << " cells written to " << c.emit << " (sweep folder " << folder.string()
              << ")\nrun each with: horde run-cell " << c.emit << " --index I   (I = 0.." << cells.size() - 1
              << "), then: horde report " << folder.string() << "\n";
    return 0;
  }
  return SweepRun(folder).run(jobs);
}

}  // namespace horde
