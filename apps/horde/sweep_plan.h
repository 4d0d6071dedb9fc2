// A sweep: one base config (or one config per variant), named variants (each a list of overrides in the command line's
// grammar), the seeds and the metrics to compare. Every (variant, seed) pair is a cell, run
// as `horde run BASE COMMON... VARIANT... run.seed=S` into cells/<variant>/seed<S>/. A plan
// comes from a sweep file (sweep_file.h) or from a multirun command line (below); either
// way it is validated, every variant's config loaded and compiled, before anything runs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dsl/diagnostics.h"

namespace horde {

// A metric to compare: a dotted path into summary.json, and which way is better.
struct SweepMetric {
  std::string path;               // `mean_episode_steps_last_tenth`, `demons.drive.mean_abs_td_error`, `series.bins.last.mean_goal_difference`
  bool higher_is_better = false;  // false: lower is better
};

// One override with where the user wrote it (for errors found when loading a cell's config).
struct PlannedOverride {
  std::string text;       // `demons.drive.answer.lambda=0.4`
  SourceLocation where;   // the sweep file position, or the command-line override
};

// A named set of overrides, on the sweep's base config or on a config of its own.
struct SweepVariant {
  std::string name;                         // unique in the sweep; names the cells' folder
  std::vector<PlannedOverride> overrides;   // after the common ones
  SourceLocation where;                     // where the variant is declared
  std::string config;                       // its own config path (usable from the working folder); empty: the base
};

// Everything a sweep runs and compares.
struct SweepPlan {
  std::string name;                      // the sweep's name (the sweep file's or the base config's stem)
  std::string base;                      // the base config path, usable from the working folder (empty when every variant names its own)
  std::vector<PlannedOverride> common;   // applied to every cell, first
  std::vector<SweepVariant> variants;    // in report order
  std::vector<std::uint64_t> seeds;      // run.seed of each cell
  std::vector<SweepMetric> metrics;      // empty: the report picks defaults from summary.json
  std::string baseline;                  // the variant the others are tested against (default: the first)
};

// One (variant, seed) cell of a sweep.
struct SweepCell {
  std::size_t index = 0;               // 0-based position in the cell list (run-cell --index)
  std::string variant;                 // its variant's name
  std::uint64_t seed = 0;              // its run.seed
  std::vector<std::string> overrides;  // common, variant, then run.seed=S
  std::string folder;                  // its run folder, relative to the sweep folder: cells/<variant>/seed<S>
  std::string config;                  // the config it runs: its variant's own, else the base
};

// The config `variant` runs: its own, else the plan's base.
const std::string& variant_config(const SweepPlan& plan, const SweepVariant& variant);

// The cells, variant by variant, seed by seed.
std::vector<SweepCell> plan_cells(const SweepPlan& plan);

// The plan of `horde sweep BASE -m OVERRIDES`: swept run.seed values are the seeds (else the
// base config's run.seed), other swept keys make one variant per grid combination, plain
// overrides apply to every cell. Errors (a malformed range) go to `diagnostics`.
std::optional<SweepPlan> plan_from_command_line(const std::string& base, const std::vector<std::string>& overrides,
                                                Diagnostics& diagnostics);

// Checks every variant's config by loading and compiling it (with the first seed); the
// errors an override causes are reported where that override was written. Also checks that
// variant names are unique and that the baseline names a variant.
void validate_plan(const SweepPlan& plan, Diagnostics& diagnostics);

// A variant name made safe for a folder name (characters other than [A-Za-z0-9._=,+-] become '_').
std::string folder_safe(const std::string& name);

}  // namespace horde
