#include "apps/horde/progress.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "apps/horde/console_log.h"

namespace horde {
namespace {

std::string duration(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}

}  // namespace

Progress::Progress(std::uint64_t total_steps, bool enabled)
    : total_(total_steps), enabled_(enabled), terminal_(isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

void Progress::update(std::uint64_t steps, std::uint64_t episodes) {
  if (!enabled_ || (steps & 1023) != 0) return;  // look at the clock every 1024 steps only
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (since < (terminal_ ? 0.2 : 10.0)) return;
  last_ = now;
  draw(steps, episodes, false);
}

void Progress::finish(std::uint64_t steps, std::uint64_t episodes) {
  if (enabled_) draw(steps, episodes, true);
}

void Progress::draw(std::uint64_t steps, std::uint64_t episodes, bool final) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(steps) / elapsed : 0;
  std::string line;
  char buf[160];
  if (total_ > 0) {
    const double done = static_cast<double>(steps) / static_cast<double>(total_);
    const int width = 24, filled = static_cast<int>(done * width);
    line = "[" + std::string(filled, '#') + std::string(width - filled, ' ') + "] ";
    const double eta = rate > 0 ? static_cast<double>(total_ - steps) / rate : 0;
    std::snprintf(buf, sizeof buf, "%3.0f%% %llu/%llu steps, %llu episodes, %.3g steps/s, %s %s", 100 * done,
                  static_cast<unsigned long long>(steps), static_cast<unsigned long long>(total_),
                  static_cast<unsigned long long>(episodes), rate, final ? "took" : "ETA",
                  duration(final ? elapsed : eta).c_str());
  } else {
    std::snprintf(buf, sizeof buf, "%llu steps, %llu episodes, %.3g steps/s, %s elapsed",
                  static_cast<unsigned long long>(steps), static_cast<unsigned long long>(episodes), rate,
                  duration(elapsed).c_str());
  }
  line += buf;
  if (terminal_) {  // redrawn in place, past std::cerr, so that console.log gets only the final line
    std::cerr.flush();
    std::fprintf(stderr, "\r\033[K%s%s", line.c_str(), final ? "\n" : "");
    std::fflush(stderr);
    if (final) ConsoleLog::note(line);
  } else {
    std::cerr << line << std::endl;
  }
}

}  // namespace horde
