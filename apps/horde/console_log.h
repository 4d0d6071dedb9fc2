// The console of a run, saved in its folder as console.log: while a ConsoleLog lives, whatever
// the program writes to std::cout and std::cerr reaches the terminal as before and the file too.
// A progress line that a terminal redraws in place is not copied line by line; its final state
// is (ConsoleLog::note), as is every line of a progress report to a pipe or file.
#pragma once

#include <filesystem>
#include <fstream>
#include <memory>
#include <streambuf>
#include <string>

namespace horde {

class ConsoleLog {
 public:
  // Appends to `file` (a resumed run continues the same log); the file is a copy of the console,
  // so a failure to write it is not an error of the run (the records themselves are checked).
  explicit ConsoleLog(const std::filesystem::path& file);
  ~ConsoleLog();  // the streams as they were
  ConsoleLog(const ConsoleLog&) = delete;
  ConsoleLog& operator=(const ConsoleLog&) = delete;

  // `line` (no newline) into the log of the living ConsoleLog only, not the terminal; none: nothing.
  static void note(const std::string& line);

 private:
  class Tee;
  std::ofstream file_;
  std::unique_ptr<Tee> out_, err_;
  std::streambuf* old_out_ = nullptr;
  std::streambuf* old_err_ = nullptr;
};

}  // namespace horde
