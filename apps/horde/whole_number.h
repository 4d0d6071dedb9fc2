// Reading a whole number typed by a user (a flag's value, a seed in a sweep): the text must
// be an integer and nothing else; the callers say what range they expect.
#pragma once

#include <optional>
#include <string>

namespace horde {

// The integer `text` spells, or nothing (empty, trailing characters, out of long long's range).
std::optional<long long> whole_number(const std::string& text);

}  // namespace horde
