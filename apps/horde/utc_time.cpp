#include "apps/horde/utc_time.h"

#include <chrono>
#include <ctime>

namespace horde {
namespace {

std::string utc_format(const char* format) {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, format, &tm);
  return buf;
}

}  // namespace

std::string utc_timestamp() { return utc_format("%Y-%m-%dT%H-%M-%SZ"); }
std::string utc_now() { return utc_format("%Y-%m-%dT%H:%M:%SZ"); }

}  // namespace horde
