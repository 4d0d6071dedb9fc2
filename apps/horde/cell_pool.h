// Running sweep cells as child processes: each cell is `horde run BASE OVERRIDES... --quiet
// --out SWEEP/FOLDER` (the program found through /proc/self/exe), in its own process group,
// printing into SWEEP/logs/<index>.log. At most `jobs` run at once; when one ends the next
// starts. SIGINT/SIGTERM to the sweep sends SIGTERM to every running cell (a run stops
// between steps and keeps what it wrote), waits for them and marks them and the cells never
// started `interrupted`.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "apps/horde/sweep_folder.h"

namespace horde {

// How a cell's process ended.
struct CellOutcome {
  std::string status;  // done, failed (exit status 1 or 2), killed (by a signal), interrupted (exit status 130, or
                       // stopped by the sweep)
  int exit_code = 0;   // its exit status, or the signal that killed it
};

// The path of the running program.
std::string self_executable();

// Starts one cell (removing what an earlier attempt left in its run folder); its pid.
pid_t start_cell(const std::string& program, const ManifestCell& cell);

// The outcome of a process status from waitpid.
CellOutcome outcome_of(int raw_status);

// Runs `cells`, `jobs` at a time; `finished` is called as each ends (interrupted ones too).
// Returns false when the sweep was interrupted.
bool run_cells(const std::vector<ManifestCell>& cells, std::size_t jobs,
               const std::function<void(const ManifestCell&, const CellOutcome&)>& finished,
               const std::function<void(const ManifestCell&)>& started = {});

}  // namespace horde
