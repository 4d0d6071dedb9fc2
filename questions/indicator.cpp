// indicator: an event of the state as a number. A question's room: its first use is an event
// cumulant (r: 1 past x = 0.3, docs/TUTORIAL.md); as an interest I it is the answer room's too.
#include "questions/indicator.h"

#include <limits>

#include "questions/question_functions.h"

namespace horde {

TypeEntry<SignalFunctionBuilder> indicator_function() {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  return {"indicator", "`inside` when min <= signal <= max, else `outside`",
          {signal_param("signal", "the signal"), number_param("min", "lower bound (inclusive)", -kInf),
           number_param("max", "upper bound (inclusive)", kInf), number_param("inside", "value inside", 1.0),
           number_param("outside", "value outside", 0.0)},
          [](const Params& p, const SignalLookup& lookup) -> std::shared_ptr<const SignalFunction> {
            return std::make_shared<Indicator>(lookup(p.text("signal")), p.number("min"), p.number("max"),
                                               p.number("inside"), p.number("outside"));
          }};
}

}  // namespace horde
