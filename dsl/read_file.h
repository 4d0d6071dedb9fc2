// Reading a whole config or Lua file into memory, with a readable reason when it fails.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace horde {

// The file's bytes, or nullopt with *error set to e.g. "cannot read 'x.yaml': no such file".
// `max_bytes` (0: unlimited) refuses a larger file before reading it.
std::optional<std::string> read_file(const std::string& path, std::string* error, std::size_t max_bytes = 0);

}  // namespace horde
