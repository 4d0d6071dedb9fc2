// The comparison table of `horde report`: for each metric, one row per variant (the
// baseline first) with what the variant changes, n, mean, sd and the 95 % confidence
// interval over its seeds, the paired t-test against the baseline on the seeds both have
// (p-value), and the best mean marked. Only runs whose status is "done" count. Inputs are
// sweep folders (variants pooled by name across sweeps) and single run folders (each its
// own variant, its changes the diff of its config.yaml from the baseline's).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "apps/horde/statistics.h"
#include "apps/horde/sweep_plan.h"

namespace horde {

// One (metric, variant) row.
struct ComparisonRow {
  SweepMetric metric;                // the metric and which way is better
  std::string variant;               // the variant's name
  std::vector<std::string> changes;  // what it changes from the base (`demons.drive.answer.lambda=0.4`)
  bool baseline = false;             // the variant the others are tested against
  bool best = false;                 // the best mean of this metric
  SampleSummary stats;               // over the seeds with a value
  std::optional<PairedTest> test;    // against the baseline, on the common seeds (none for the baseline)
};

// The finished runs of one variant (for its learning curve).
struct VariantRuns {
  std::string variant;                         // the variant's name
  std::vector<std::filesystem::path> folders;  // its done run folders, one per seed
};

// The whole table.
struct Comparison {
  std::vector<ComparisonRow> rows;  // metric by metric, baseline first
  std::vector<std::string> notes;   // runs left out (not done, metric missing)
  std::vector<VariantRuns> runs;    // per variant, the baseline first
};

// Reads the folders and builds the table; std::runtime_error when an input is neither a
// sweep folder nor a run folder, or holds no finished run.
Comparison compare_folders(const std::vector<std::filesystem::path>& inputs);

// The table as Markdown (with the notes below it).
std::string comparison_markdown(const Comparison& comparison);

// The table as CSV, one row per (metric, variant).
std::string comparison_csv(const Comparison& comparison);

}  // namespace horde
