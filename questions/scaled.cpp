// scaled: a·x + b. A question's room: it shapes cumulants (r, z) out of signals, the paper's
// question functions; I and λ accept it too.
#include "questions/question_functions.h"

namespace horde {
namespace {

class Scaled final : public SignalFunction {
 public:
  Scaled(Index x, double a, double b) : x_(x), a_(a), b_(b) {}
  double evaluate(std::span<const double> s) const override { return a_ * s[x_] + b_; }
  std::string describe() const override { return "scaled"; }

 private:
  Index x_;
  double a_, b_;
};

}  // namespace

TypeEntry<SignalFunctionBuilder> scaled_function() {
  return {"scaled", "scale·signal + offset", {signal_param("signal", "the signal"),
           number_param("scale", "multiplier", 1.0), number_param("offset", "added after scaling", 0.0)},
          [](const Params& p, const SignalLookup& lookup) -> std::shared_ptr<const SignalFunction> {
            return std::make_shared<Scaled>(lookup(p.text("signal")), p.number("scale"), p.number("offset"));
          }};
}

}  // namespace horde
