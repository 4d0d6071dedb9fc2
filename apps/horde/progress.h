// Progress of a run on stderr: a bar redrawn in place when stderr is a terminal (steps/s,
// ETA), plain periodic lines otherwise (so logs stay readable).
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace horde {

class Progress {
 public:
  Progress(std::uint64_t total_steps, bool enabled);  // total 0: unknown (no ETA)
  void update(std::uint64_t steps, std::uint64_t episodes);  // cheap when nothing is due
  void finish(std::uint64_t steps, std::uint64_t episodes);  // the last line

 private:
  void draw(std::uint64_t steps, std::uint64_t episodes, bool final);
  std::uint64_t total_;
  bool enabled_, terminal_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace horde
