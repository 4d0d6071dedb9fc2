// run.log.means: each logged metric's mean over the steps since the last log line, written to
// metrics.csv as "<metric>_mean" rows beside the last-step samples (a learning curve that does
// not depend on where the log line falls). The running sums are part of a run's checkpoint.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "apps/horde/run_record.h"

namespace horde {

class Horde;

class IntervalMeans {
 public:
  // Tracks the metrics of `wanted` (prediction, td_error, ude, rupee) for every demon of `horde`.
  void track(const Horde& horde, const std::vector<std::string>& wanted);
  void add(const Horde& horde);  // after every step
  // One "<metric>_mean" row per demon and tracked metric at the Horde's step, then the sums restart.
  void write_rows(MetricsWriter& metrics, const Horde& horde);
  template <class Archive>
  void fields(Archive& a) {  // the running sums, for checkpoints
    a.io(sums_);
    a.io(steps_);
  }

 private:
  std::vector<int> metrics_;   // the tracked metrics: 0 prediction, 1 td_error, 2 ude, 3 rupee
  std::vector<double> sums_;   // per demon and tracked metric, the sum since the last rows
  std::uint64_t steps_ = 0;    // steps in those sums
};

}  // namespace horde
