#include "dsl/read_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace horde {

std::optional<std::string> read_file(const std::string& path, std::string* error, std::size_t max_bytes) {
  std::error_code code;
  if (!std::filesystem::exists(path, code)) {
    *error = "cannot read '" + path + "': no such file";
    return std::nullopt;
  }
  if (std::filesystem::is_directory(path, code)) {
    *error = "cannot read '" + path + "': it is a folder";
    return std::nullopt;
  }
  if (const std::uintmax_t size = std::filesystem::file_size(path, code); max_bytes > 0 && !code && size > max_bytes) {
    *error = "cannot read '" + path + "': " + std::to_string(size) + " bytes, more than the " +
             std::to_string(max_bytes >> 20) + " MiB a config file may have";
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = "cannot read '" + path + "': permission denied or unreadable";
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace horde
