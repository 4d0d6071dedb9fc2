// Metrics of a finished run, read from its summary.json by dotted path: object keys
// (`mean_episode_steps_last_tenth`, `series.mean_goal_difference`), array elements by index
// (`series.bins.0`, negative from the end, `last`) or, in arrays of objects with a "name",
// by name (`demons.drive.mean_abs_td_error`).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "apps/horde/sweep_plan.h"

namespace horde {

// A run folder's summary.json (null when missing or unreadable).
nlohmann::json read_summary(const std::filesystem::path& run_folder);

// The number at `path` in `summary`; nullopt when absent or not a number.
std::optional<double> summary_value(const nlohmann::json& summary, const std::string& path);

// What to compare when a sweep names no metrics: a series' mean goal difference (whole and
// last bin, higher is better), else the mean episode length over the last tenth, and every
// demon's mean |TD error| (lower is better).
std::vector<SweepMetric> default_metrics(const nlohmann::json& summary);

}  // namespace horde
