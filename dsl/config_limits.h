// Limits on what one config file may be and expand to, so that a tiny file cannot take
// gigabytes (a YAML alias bomb, one Lua table referenced 10^8 times) and a huge one cannot
// take minutes before its first error. Both are located errors, exit status 2.
#pragma once

#include <cstddef>

namespace horde {

struct ConfigLimits {
  std::size_t file_bytes = std::size_t{4} << 20;  // bytes one YAML or Lua config file may have
  std::size_t values = 500'000;                   // values one file may convert to (every use of an alias or shared table counts)
};

}  // namespace horde
