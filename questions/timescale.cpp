// timescale: the constant γ = 1 − 1/steps of a prediction over about `steps` steps (nexting):
// a termination function, a question function.
#include <sstream>

#include "questions/question_functions.h"

namespace horde {
namespace {

class Constant final : public SignalFunction {
 public:
  Constant(double value, std::string what) : value_(value), what_(std::move(what)) {}
  double evaluate(std::span<const double>) const override { return value_; }
  std::string describe() const override { return what_; }

 private:
  double value_;
  std::string what_;
};

}  // namespace

TypeEntry<SignalFunctionBuilder> timescale_function() {
  return {"timescale", "γ = 1 − 1/steps: a prediction over about `steps` steps (nexting)",
          {bounded(required(number_param("steps", "the timescale in steps")), 1.0, std::nullopt)},
          [](const Params& p, const SignalLookup&) -> std::shared_ptr<const SignalFunction> {
            std::ostringstream what;
            what << "timescale " << p.number("steps");
            return std::make_shared<Constant>(1.0 - 1.0 / p.number("steps"), what.str());
          }};
}

}  // namespace horde
