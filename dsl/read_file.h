// Reading a whole config or Lua file into memory, with a readable reason when it fails.
#pragma once

#include <optional>
#include <string>

namespace horde {

// The file's bytes, or nullopt with *error set to e.g. "cannot read 'x.yaml': no such file".
std::optional<std::string> read_file(const std::string& path, std::string* error);

}  // namespace horde
