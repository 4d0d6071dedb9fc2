// SIGINT and SIGTERM during a run: the handler only raises a flag; the run loop looks at it
// between steps (or games), stops cleanly and keeps what it wrote.
#pragma once

#include <atomic>

namespace horde {

// The exit status of a run or sweep stopped by SIGINT/SIGTERM (128 + SIGINT, as shells report it).
inline constexpr int kInterruptedExit = 130;

// Raised by SIGINT/SIGTERM while an InterruptGuard lives.
extern std::atomic<bool> interrupted;

// Installs the handlers (and lowers the flag); restores the previous ones when it ends.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  void (*old_int_)(int);
  void (*old_term_)(int);
};

}  // namespace horde
