#include "apps/horde/console_log.h"

#include <iostream>

namespace horde {
namespace {

ConsoleLog* living = nullptr;  // the one whose file note() writes to
std::ofstream* living_file = nullptr;

}  // namespace

// Writes every character to the console's own buffer and to the log file's.
class ConsoleLog::Tee : public std::streambuf {
 public:
  Tee(std::streambuf* console, std::streambuf* file) : console_(console), file_(file) {}

 protected:
  int overflow(int c) override {
    if (c == traits_type::eof()) return traits_type::not_eof(c);
    file_->sputc(static_cast<char>(c));
    return console_->sputc(static_cast<char>(c));
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    file_->sputn(s, n);
    return console_->sputn(s, n);
  }
  int sync() override {
    file_->pubsync();
    return console_->pubsync();
  }

 private:
  std::streambuf* console_;
  std::streambuf* file_;
};

ConsoleLog::ConsoleLog(const std::filesystem::path& file) : file_(file, std::ios::app) {
  if (!file_) return;  // no copy of the console; the run goes on
  out_ = std::make_unique<Tee>(std::cout.rdbuf(), file_.rdbuf());
  err_ = std::make_unique<Tee>(std::cerr.rdbuf(), file_.rdbuf());
  old_out_ = std::cout.rdbuf(out_.get());
  old_err_ = std::cerr.rdbuf(err_.get());
  living = this;
  living_file = &file_;
}

ConsoleLog::~ConsoleLog() {
  if (!old_out_) return;
  std::cout.flush();
  std::cerr.flush();
  std::cout.rdbuf(old_out_);
  std::cerr.rdbuf(old_err_);
  if (living == this) living = nullptr, living_file = nullptr;
}

void ConsoleLog::note(const std::string& line) {
  if (living_file) *living_file << line << '\n' << std::flush;
}

}  // namespace horde
