// The error type for bad soccer configuration: unknown keys, bad values, bad files.
#pragma once

#include <stdexcept>

namespace horde::soccer {

// what() reads "<file>:<line>:<column>: <key path>: <what is wrong>" when the place is known.
class ConfigError : public std::runtime_error {
 public:
  // Constructed from the full message.
  using std::runtime_error::runtime_error;
};

}  // namespace horde::soccer
