// A derived signal: a function of the signals computed before it (the environment's
// observation, then the derived signals declared earlier). The DSL implements it for native
// expressions and for Lua functions; core/ knows neither. Evaluated once per step, in
// declaration order, on the thread that steps the Horde.
#pragma once

#include <span>
#include <string>

namespace horde {

class SignalFunction {
 public:
  virtual ~SignalFunction() = default;
  // The value at the current state; `signals` holds every slot, those after this one stale.
  virtual double evaluate(std::span<const double> signals) const = 0;
  virtual std::string describe() const = 0;  // for messages: "lua function at demons.lua:12"
};

}  // namespace horde
