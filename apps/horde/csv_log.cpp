#include "apps/horde/csv_log.h"

#include <stdexcept>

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

CsvLog::CsvLog(const fs::path& file, std::uint64_t bytes) : file_(file) {
  cut_back(file, bytes);
  out_.open(file, std::ios::app);
  if (!out_) throw std::runtime_error(file.string() + ": cannot write");
}

void CsvLog::line(const std::string& text) { out_ << text << '\n'; }

std::uint64_t CsvLog::bytes() {
  out_.flush();
  if (!out_) throw std::runtime_error(file_.string() + ": cannot write (disk full?)");
  return fs::file_size(file_);
}

}  // namespace horde
