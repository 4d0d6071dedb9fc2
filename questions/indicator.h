// `inside` when min <= x <= max, else `outside`: the event a cumulant counts (indicator) and
// the pseudo-termination of a γ (terminate_when: 0 inside, γ outside).
#pragma once

#include "core/horde/signal_function.h"
#include "core/real.h"

namespace horde {

class Indicator final : public SignalFunction {
 public:
  Indicator(Index x, double lo, double hi, double inside, double outside)
      : x_(x), lo_(lo), hi_(hi), inside_(inside), outside_(outside) {}
  double evaluate(std::span<const double> s) const override {
    return s[x_] >= lo_ && s[x_] <= hi_ ? inside_ : outside_;
  }
  std::string describe() const override { return "indicator"; }

 private:
  Index x_;
  double lo_, hi_, inside_, outside_;
};

}  // namespace horde
