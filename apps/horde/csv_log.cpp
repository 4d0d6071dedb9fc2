#include "apps/horde/csv_log.h"

#include <cerrno>
#include <stdexcept>

#include "apps/horde/checked_files.h"

namespace horde {
namespace fs = std::filesystem;

CsvLog::CsvLog(const fs::path& file, const std::string& header) : file_(file), out_(file, std::ios::trunc) {
  if (!out_) throw std::runtime_error(file.string() + ": cannot write");
  out_ << header;
}

void cut_back(const fs::path& file, std::uint64_t bytes) {
  std::error_code ec;
  const std::uint64_t size = fs::file_size(file, ec);
  if (ec || size < bytes)
    throw std::runtime_error(file.string() + ": cannot resume: the file " +
                             (ec ? "is missing" : "has " + std::to_string(size) + " bytes") + ", the checkpoint expects " +
                             std::to_string(bytes));
  fs::resize_file(file, bytes, ec);
  if (ec) throw std::runtime_error(file.string() + ": cannot cut back to byte " + std::to_string(bytes));
}

std::string dropped_after_checkpoint(const std::vector<std::pair<fs::path, std::uint64_t>>& files, const std::string& at) {
  std::string list;
  for (const auto& [file, offset] : files) {
    std::error_code ec;
    const std::uint64_t size = fs::file_size(file, ec);
    if (ec || size <= offset) continue;
    list += (list.empty() ? "" : ", ") + file.filename().string() + " " + std::to_string(size - offset) + " bytes";
  }
  if (list.empty()) return "";
  return "resume: dropping what was written after the checkpoint at " + at + " (" + list +
         "); those rows are written again";
}

CsvLog::CsvLog(const fs::path& file, std::uint64_t bytes) : file_(file) {
  cut_back(file, bytes);
  out_.open(file, std::ios::app);
  if (!out_) throw std::runtime_error(file.string() + ": cannot write");
}

void CsvLog::line(const std::string& text) {
  out_ << text << '\n';
  if (!out_) throw write_error(file_, errno);
}

void CsvLog::flush() {
  out_.flush();
  if (!out_) throw write_error(file_, errno);
}

std::uint64_t CsvLog::bytes() {
  flush();
  return fs::file_size(file_);
}

}  // namespace horde
