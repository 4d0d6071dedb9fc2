// Wall-clock times in UTC, as the run records write them.
#pragma once

#include <string>

namespace horde {

std::string utc_timestamp();  // now, as a folder name: 2026-12-19T21-40-00Z
std::string utc_now();        // now, in ISO 8601: 2026-12-19T21:40:00Z

}  // namespace horde
