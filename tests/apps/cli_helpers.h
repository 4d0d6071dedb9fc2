// Shorthands for the end-to-end tests of the `horde` program: run the real binary, read files.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace horde::testing {

struct Result {
  int status;        // exit status (-1 if the program did not exit normally)
  std::string out;   // stdout and stderr together
};

// Runs a shell command line and collects what it printed (stdout and stderr).
inline Result run_shell(const std::string& command_line) {
  const std::string command = command_line + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (std::size_t n = fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  const int raw = pclose(pipe);
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, out};
}

// Runs `horde ARGS` through the shell and collects what it printed.
inline Result run_horde(const std::string& args) { return run_shell(std::string(HORDE_BINARY) + " " + args); }

// Starts `horde ARGS` in the background, its stdout and stderr to `log`; its pid (wait for it
// with waitpid).
inline pid_t start_horde(const std::vector<std::string>& args, const std::string& log = "/dev/null") {
  std::vector<std::string> argv = {HORDE_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  const pid_t pid = fork();
  if (pid == 0) {
    if (!std::freopen(log.c_str(), "w", stdout)) _exit(126);
    dup2(STDOUT_FILENO, STDERR_FILENO);  // one file offset: neither stream overwrites the other
    std::vector<char*> raw;
    for (auto& a : argv) raw.push_back(a.data());
    raw.push_back(nullptr);
    execv(raw[0], raw.data());
    _exit(127);
  }
  return pid;
}

// A shipped example config: configs/examples/NAME.
inline std::string config(const std::string& name) {
  return std::string(HORDE_SOURCE_DIR) + "/configs/examples/" + name;
}

// A file's bytes ("" if it cannot be read).
inline std::string read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh temporary folder per test (temp/<prefix>_<pid>_<test name>), removed afterwards.
class TempFolderTest : public ::testing::Test {
 protected:
  explicit TempFolderTest(std::string prefix) : prefix_(std::move(prefix)) {}
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           (prefix_ + "_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;  // the test's folder

 private:
  std::string prefix_;
};

}  // namespace horde::testing
