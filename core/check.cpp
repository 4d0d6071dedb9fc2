#include "core/check.h"

#include <sstream>

namespace horde {
namespace {

[[noreturn]] void fail(std::string_view where, std::string_view name, double value, std::string_view expected) {
  std::ostringstream msg;
  msg << where << ": " << name << " = " << value << ": expected " << expected;
  throw InvalidParameter(msg.str());
}

}  // namespace

void require_in_range(std::string_view where, std::string_view name, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {  // also catches NaN
    std::ostringstream expected;
    expected << "a value in [" << lo << ", " << hi << "]";
    fail(where, name, value, expected.str());
  }
}

void require_positive(std::string_view where, std::string_view name, double value) {
  if (!(value > 0) || !std::isfinite(value)) fail(where, name, value, "a finite value > 0");
}

void require_non_negative(std::string_view where, std::string_view name, double value) {
  if (!(value >= 0) || !std::isfinite(value)) fail(where, name, value, "a finite value >= 0");
}

void require_at_least_one(std::string_view where, std::string_view name, long long value) {
  if (value < 1) fail(where, name, static_cast<double>(value), "an integer >= 1");
}

}  // namespace horde
