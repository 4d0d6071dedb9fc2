#include "core/features/non_finite_input.h"

#include <cmath>
#include <sstream>

namespace horde {
namespace {

std::string message(const std::string& where, Index input, double value, const std::string& why) {
  std::ostringstream msg;
  msg << where << ": input " << input << " = ";
  if (std::isnan(value)) msg << "nan";  // the sign of a NaN is noise; print it one way
  else msg << value;
  msg << ": " << why;
  return msg.str();
}

}  // namespace

NonFiniteInput::NonFiniteInput(const std::string& where, Index input, double value, const std::string& why)
    : std::domain_error(message(where, input, value, why)), input_(input), value_(value) {}

}  // namespace horde
