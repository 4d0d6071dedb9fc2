#include "core/learners/transition.h"

#include <cmath>
#include <sstream>

#include "core/check.h"

namespace horde {
namespace {

void require_finite(std::string_view where, std::string_view name, double value) {
  if (!std::isfinite(value)) {
    std::ostringstream msg;
    msg << where << ": " << name << " = " << value << ": expected a finite value";
    throw InvalidParameter(msg.str());
  }
}

}  // namespace

void check_transition(std::string_view where, const Transition& t) {
  require_non_negative(where, "rho", t.rho);
  require_in_range(where, "interest", t.interest, 0, 1);
  require_in_range(where, "gamma", t.gamma, 0, 1);
  require_in_range(where, "lambda", t.lambda, 0, 1);
  require_finite(where, "reward", t.reward);
  require_finite(where, "z", t.z);
  require_in_range(where, "gamma_next", t.gamma_next, 0, 1);
  require_in_range(where, "lambda_next", t.lambda_next, 0, 1);
}

}  // namespace horde
