// Hydra-style multirun values (`horde sweep BASE -m key=a,b,c run.seed='range(1,6)'`): a
// comma list `a,b,c` (commas inside [], {}, () or quotes do not split), `range(a,b[,step])`
// (b excluded, integers or reals) and `choice(a,b,...)`, each a list of override values; and
// the expansion of several swept keys into cells, by grid (every combination, the last key
// varying fastest, as Hydra does) or by zip (the k-th value of every key together).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace horde {

// One swept key with its values, each an override value text (`0.4`, `[1, 2]`).
struct SweepAxis {
  std::string key;                  // the override's left side, with any +/++ prefix: `demons.drive.answer.lambda`
  std::vector<std::string> values;  // in sweep order
};

// How several axes combine into cells.
enum class Expansion { grid, zip };

// The values of a sweep text; nullopt when `text` is one plain value. A malformed range or
// choice sets *error (and returns an empty list).
std::optional<std::vector<std::string>> sweep_values(std::string_view text, std::string* error);

// Splits `key=value` into its key (with +/++ prefix) and value; nullopt without '='.
std::optional<std::pair<std::string, std::string>> split_override(std::string_view text);

// Every combination of the axes as override lists (`key=value`, in axis order): grid or zip.
// Zip needs axes of equal lengths (std::invalid_argument otherwise). No axes: one empty cell.
std::vector<std::vector<std::string>> expand_axes(const std::vector<SweepAxis>& axes, Expansion expansion);

// The variant name of one combination: `key=value` joined by ',', each key shortened to its
// last segment when no other axis shares that segment (`lambda=0.4,alpha=0.1`).
std::string combination_name(const std::vector<SweepAxis>& axes, const std::vector<std::string>& overrides);

}  // namespace horde
