// clip: x clamped to [min, max]. A question's room: it bounds a cumulant (a reward clipped as
// in DQN); I and λ accept it too.
#include <algorithm>
#include <limits>

#include "questions/question_functions.h"

namespace horde {
namespace {

class Clip final : public SignalFunction {
 public:
  Clip(Index x, double lo, double hi) : x_(x), lo_(lo), hi_(hi) {}
  double evaluate(std::span<const double> s) const override { return std::clamp(s[x_], lo_, hi_); }
  std::string describe() const override { return "clip"; }

 private:
  Index x_;
  double lo_, hi_;
};

}  // namespace

TypeEntry<SignalFunctionBuilder> clip_function() {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  return {"clip", "signal clamped to [min, max]",
          {signal_param("signal", "the signal"), number_param("min", "lower bound", -kInf),
           number_param("max", "upper bound", kInf)},
          [](const Params& p, const SignalLookup& lookup) -> std::shared_ptr<const SignalFunction> {
            return std::make_shared<Clip>(lookup(p.text("signal")), p.number("min"), p.number("max"));
          }};
}

}  // namespace horde
