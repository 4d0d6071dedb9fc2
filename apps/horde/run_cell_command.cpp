// horde run-cell MANIFEST --index I: runs one cell of a manifest (horde sweep --emit) into
// its sweep folder, as a cluster job does (scripts/slurm_sweep.sh), and indexes it. Many
// run-cell processes may share one sweep folder: each writes only its own run folder, log
// and index row (the sweep's status.json is left alone; horde report reads the run folders).
#include <iostream>

#include "apps/horde/cell_pool.h"
#include "apps/horde/commands.h"
#include "apps/horde/results_index.h"
#include "apps/horde/sweep_folder.h"

namespace horde {

int run_cell_command(const CommandLine& c) {
  const std::vector<ManifestCell> manifest = read_manifest(c.positional[0]);
  if (*c.index >= manifest.size())
    throw UsageError("--index " + std::to_string(*c.index) + ": the manifest has " + std::to_string(manifest.size()) +
                     " cells (0.." + std::to_string(manifest.size() - 1) + ")");
  const ManifestCell& cell = manifest[*c.index];
  const SweepRecord record = read_sweep(cell.sweep);
  CellOutcome outcome;
  run_cells({cell}, 1, [&](const ManifestCell&, const CellOutcome& o) { outcome = o; });
  ResultsIndex(std::filesystem::path(cell.sweep) / "index.sqlite").record(cell_row(record, cell.cell, outcome.status));
  std::cout << "cell " << cell.cell.index << " (" << cell.cell.variant << ", seed " << cell.cell.seed << "): " << outcome.status
            << "; run folder " << (std::filesystem::path(cell.sweep) / cell.cell.folder).string() << "\n";
  if (outcome.status == "interrupted") return 130;
  return outcome.status == "done" ? 0 : 1;
}

}  // namespace horde
