// terminate_when: a state-dependent γ, 0 (a pseudo-termination) while the signal is in
// [min, max], else `gamma`: the paper's termination function, a question function.
#include <limits>

#include "questions/indicator.h"
#include "questions/question_functions.h"

namespace horde {

TypeEntry<SignalFunctionBuilder> terminate_when_function() {
  return {"terminate_when", "γ that is 0 (a pseudo-termination) while min <= signal <= max, else gamma",
          {signal_param("signal", "the signal that signals termination"),
           number_param("min", "lower bound (inclusive)", 0.5),
           number_param("max", "upper bound (inclusive)", std::numeric_limits<double>::infinity()),
           bounded(number_param("gamma", "γ when not terminating", 1.0), 0.0, 1.0)},
          [](const Params& p, const SignalLookup& lookup) -> std::shared_ptr<const SignalFunction> {
            return std::make_shared<Indicator>(lookup(p.text("signal")), p.number("min"), p.number("max"), 0.0,
                                               p.number("gamma"));
          }};
}

}  // namespace horde
