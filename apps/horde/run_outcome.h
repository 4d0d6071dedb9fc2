// Closing a run's records when some may fail to be written (a full disk): each write is
// attempted, and a failure turns the run's status to "failed" with the error added to its
// reason (once), so that the run fails loudly and what can still be written is.
#pragma once

#include <exception>
#include <string>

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

}  // namespace horde
