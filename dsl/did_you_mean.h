// "Did you mean ...?" for misspelt keys, types and names: the closest known word by edit
// distance, offered only when it is close enough to be a plausible typo.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace horde {

// Optimal-string-alignment distance (insertions, deletions, substitutions, adjacent swaps),
// ignoring ASCII case.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `word`, if within max(1, |word|/3) edits (ties: the first listed).
std::optional<std::string> closest_match(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace horde
