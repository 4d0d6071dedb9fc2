// Parameter validation: learners and feature maps reject bad parameters at construction
// with a message that names the parameter, the value and what was expected.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

namespace horde {

// Thrown for a parameter outside its domain; what() reads "<where>: <name> = <value>: expected ...".
class InvalidParameter : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Throws InvalidParameter unless lo <= value <= hi (and value is finite).
void require_in_range(std::string_view where, std::string_view name, double value, double lo, double hi);
// Throws InvalidParameter unless value > 0 and finite.
void require_positive(std::string_view where, std::string_view name, double value);
// Throws InvalidParameter unless value >= 0 and finite.
void require_non_negative(std::string_view where, std::string_view name, double value);
// Throws InvalidParameter unless value >= 1 (counts: tilings, memory, actions, capacities).
void require_at_least_one(std::string_view where, std::string_view name, long long value);

}  // namespace horde
