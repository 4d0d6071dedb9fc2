// An append-only CSV file of a run (episodes.csv, timing.csv) that a resumed run reopens cut
// back to a checkpoint's offset, so no row is duplicated or lost.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace horde {

// Cuts `file` back to its first `bytes` (a checkpoint's offset) for a resumed run;
// std::runtime_error naming the file when it is missing or shorter.
void cut_back(const std::filesystem::path& file, std::uint64_t bytes);

// What a resumed run drops, for the console: "" when each (file, offset) of `files` is at most
// its offset long, else one line naming the files that gained bytes after the checkpoint `at`
// (rows that are written again; the torn last row of a killed run among them).
std::string dropped_after_checkpoint(const std::vector<std::pair<std::filesystem::path, std::uint64_t>>& files,
                                     const std::string& at);

class CsvLog {
 public:
  // A new file that starts with `header` (one line, with its newline).
  CsvLog(const std::filesystem::path& file, const std::string& header);
  // The file of a resumed run, cut back to its first `bytes`; std::runtime_error when shorter.
  CsvLog(const std::filesystem::path& file, std::uint64_t bytes);
  void line(const std::string& text);  // one row, its newline added; std::runtime_error once a write failed
  void flush();                        // std::runtime_error naming the file and the reason when a write failed
  std::uint64_t bytes();  // the file's size with every row so far written (flushes)

 private:
  std::filesystem::path file_;
  std::ofstream out_;
};

}  // namespace horde
