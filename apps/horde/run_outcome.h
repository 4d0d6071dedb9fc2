// Closing a run's records when some may fail to be written (a full disk): each write is
// attempted, and a failure turns the run's status to "failed" with the error added to its
// reason (once), so that the run fails loudly and what can still be written is.
#pragma once

#include <cstdint>
#include <exception>
#include <string>

#include "apps/horde/run_record.h"

namespace horde {

// status: done, interrupted or failed; reason: why it is not done.
template <class Write>
void attempt_write(std::string& status, std::string& reason, Write&& write) {
  try {
    write();
  } catch (const std::exception& e) {
    if (status != "failed") reason = e.what();
    else if (reason.find(e.what()) == std::string::npos) reason += std::string("; ") + e.what();
    status = "failed";
  }
}

// The last record of a run, its status.json (`progress`: steps, or games of a series;
// `checkpoint`: that of the last checkpoint). When it cannot be written the run has failed,
// and its reason says so.
inline void record_final_status(const RunRecord& record, std::string& status, std::string& reason,
                                std::uint64_t progress, std::int64_t checkpoint) {
  try {
    record.set_status(status, reason, progress, checkpoint);
  } catch (const std::exception& e) {
    status = "failed";
    reason += std::string("; and the status cannot be recorded: ") + e.what();
  }
}

}  // namespace horde
