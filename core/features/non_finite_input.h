// The error a feature map throws when an input signal is NaN (or infinite where that has no
// meaning). It carries the input's position so that the caller (the DSL runtime) can name the
// signal: "signal 'ball_distance' (input 3) is NaN at step 1042".
#pragma once

#include <stdexcept>
#include <string>

#include "core/real.h"

namespace horde {

class NonFiniteInput : public std::domain_error {
 public:
  // what(): "<where>: input <input> = <value>: <why>", e.g. "TileCoder: input 3 = nan: ...".
  NonFiniteInput(const std::string& where, Index input, double value, const std::string& why);
  Index input() const noexcept { return input_; }  // position of the offending value in the input array
  double value() const noexcept { return value_; }  // the value itself (NaN or +-inf)

 private:
  Index input_;   // position in the input array
  double value_;  // the offending value
};

}  // namespace horde
