// The signals the tests of the type tables read (tests/questions, tests/answers): 0 = x,
// 1 = y, 2 = flag, and a state of them.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "core/real.h"

namespace horde::testing {

inline Index sample_lookup(const std::string& name) {
  if (name == "x") return 0;
  if (name == "y") return 1;
  if (name == "flag") return 2;
  throw std::invalid_argument("unknown signal '" + name + "'");
}

inline std::vector<double> sample_state() { return {2.0, -3.0, 1.0}; }  // x, y, flag

}  // namespace horde::testing
