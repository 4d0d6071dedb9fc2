// The folder a sweep writes (sweeps/<name>/<UTC time>/ unless --out):
//   command.txt    the command line that made it
//   sweep.json     name, base config, baseline, metrics, variants (their overrides, own config), seeds
//   cells.jsonl    the expanded cells, one JSON object a line: index, variant, seed,
//                  overrides, folder, base and sweep (absolute paths): also the manifest
//                  that `horde run-cell` reads (`horde sweep --emit` writes a copy)
//   status.json    each cell's status: pending, running, done, failed, interrupted
//   cells/<variant>/seed<S>/   each cell's run folder (its own status.json is the truth)
//   logs/<index>.log           what the cell's process printed
//   index.sqlite   the results index (results_index.h); report.md, report.csv
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "apps/horde/sweep_plan.h"

namespace horde {

// One cell as a manifest line holds it.
struct ManifestCell {
  SweepCell cell;
  std::string base;   // the base config, absolute
  std::string sweep;  // the sweep folder, absolute
};

// A variant as the sweep folder records it.
struct RecordedVariant {
  std::string name;                    // its name
  std::vector<std::string> overrides;  // what it changes from the base (common overrides aside)
  std::string config;                  // its own config (absolute), when not the base
};

// A sweep folder read back.
struct SweepRecord {
  std::filesystem::path folder;      // where it is
  std::string name, base, baseline;  // as in SweepPlan
  std::vector<SweepMetric> metrics;  // as in SweepPlan
  std::vector<RecordedVariant> variants;  // in report order
  std::vector<SweepCell> cells;      // from cells.jsonl
};

// Creates the sweep folder (`out`, or sweeps/<name>/<UTC time>); std::runtime_error when `out`
// exists and is not empty.
std::filesystem::path create_sweep_folder(const std::string& out, const std::string& name);

// Writes command.txt, sweep.json, cells.jsonl and an all-pending status.json.
void write_sweep(const std::filesystem::path& folder, const SweepPlan& plan, const std::vector<SweepCell>& cells,
                 const std::string& command);

// Reads sweep.json and cells.jsonl; std::runtime_error naming the file when they are missing or bad.
SweepRecord read_sweep(const std::filesystem::path& folder);

// Reads a manifest (cells.jsonl); std::runtime_error naming the file and line when bad.
std::vector<ManifestCell> read_manifest(const std::filesystem::path& file);

// True when `folder` holds a sweep (sweep.json).
bool is_sweep_folder(const std::filesystem::path& folder);

// The status a cell's run folder records: done, failed, running, ... ("pending" with no folder;
// "killed" for "running" written by a process gone from this host).
std::string run_folder_status(const std::filesystem::path& run_folder);

// The statuses status.json records, by cell index (empty when it is missing or unreadable).
std::vector<std::string> read_cell_statuses(const std::filesystem::path& folder);

// Rewrites status.json with one status per cell (statuses[k] for cells[k]).
void write_cell_statuses(const std::filesystem::path& folder, const std::vector<SweepCell>& cells,
                         const std::vector<std::string>& statuses);

// The command line as one shell-quoted line.
std::string quoted_command(const std::vector<std::string>& args);

}  // namespace horde
