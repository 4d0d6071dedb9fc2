// product: Π_k x_k. A question's room: it gates a cumulant by an event (r·flag); I and λ
// accept it too.
#include "questions/question_functions.h"

namespace horde {
namespace {

class Product final : public SignalFunction {
 public:
  explicit Product(std::vector<Index> xs) : xs_(std::move(xs)) {}
  double evaluate(std::span<const double> s) const override {
    double p = 1;
    for (Index x : xs_) p *= s[x];
    return p;
  }
  std::string describe() const override { return "product"; }

 private:
  std::vector<Index> xs_;
};

}  // namespace

TypeEntry<SignalFunctionBuilder> product_function() {
  return {"product", "product of signals", {typed_param("signals", ParamSpec::Type::signals, "the signals", true)},
          [](const Params& p, const SignalLookup& lookup) -> std::shared_ptr<const SignalFunction> {
            return std::make_shared<Product>(lookup_all(p.names("signals"), lookup));
          }};
}

}  // namespace horde
