// sum: Σ_k w_k·x_k (w = 1 when not given). A question's room: the paper's cumulants are
// weighted sums of signals (r = ball Δx − 0.01·cycles − 5·crowded); I and λ accept it too.
#include "questions/question_functions.h"

namespace horde {
namespace {

class Sum final : public SignalFunction {
 public:
  Sum(std::vector<Index> xs, std::vector<double> ws) : xs_(std::move(xs)), ws_(std::move(ws)) {}
  double evaluate(std::span<const double> s) const override {
    double total = 0;
    for (std::size_t k = 0; k < xs_.size(); ++k) total += ws_[k] * s[xs_[k]];
    return total;
  }
  std::string describe() const override { return "sum"; }

 private:
  std::vector<Index> xs_;
  std::vector<double> ws_;
};

}  // namespace

TypeEntry<SignalFunctionBuilder> sum_function() {
  ParamSpec signals = typed_param("signals", ParamSpec::Type::signals, "the signals", true);
  ParamSpec weights = typed_param("weights", ParamSpec::Type::numbers, "one weight per signal (default 1 each)", false);
  return {"sum", "weighted sum of signals: Σ weights[k]·signals[k]", {signals, weights},
          [](const Params& p, const SignalLookup& lookup) -> std::shared_ptr<const SignalFunction> {
            auto xs = lookup_all(p.names("signals"), lookup);
            std::vector<double> ws = p.has("weights") ? p.numbers("weights") : std::vector<double>(xs.size(), 1.0);
            if (ws.size() != xs.size())
              throw std::invalid_argument("weights: " + std::to_string(ws.size()) + " weights for " +
                                          std::to_string(xs.size()) + " signals");
            return std::make_shared<Sum>(std::move(xs), std::move(ws));
          }};
}

}  // namespace horde
