#include "apps/horde/interrupt.h"

#include <csignal>

namespace horde {

std::atomic<bool> interrupted{false};

namespace {
extern "C" void on_interrupt(int) { interrupted = true; }
}  // namespace

InterruptGuard::InterruptGuard() {
  interrupted = false;
  old_int_ = std::signal(SIGINT, on_interrupt);
  old_term_ = std::signal(SIGTERM, on_interrupt);
}

InterruptGuard::~InterruptGuard() {
  std::signal(SIGINT, old_int_);
  std::signal(SIGTERM, old_term_);
}

}  // namespace horde
