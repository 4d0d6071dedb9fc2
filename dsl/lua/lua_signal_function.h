// Lua functions at run time: signals, cumulants, γ, λ and interests written in Lua become
// core SignalFunctions, and Lua policies become PolicyFunctions. Every function of a config
// reads the state through one shared view `s` (a userdata: s.name is the current value of
// signal `name`), so nothing is copied into Lua per step; functions with the same identity
// are compiled to one derived signal and so evaluated once per step.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/horde/blueprint.h"
#include "core/horde/signal_function.h"
#include "dsl/lua/lua_function.h"

namespace horde {

// The `s` argument of every Lua function of one state: a read-only view of the signal vector.
class LuaSignalView {
 public:
  // Registers the view in `state` for these signal names (in slot order).
  LuaSignalView(std::shared_ptr<LuaState> state, const std::vector<std::string>& names);
  ~LuaSignalView();
  LuaSignalView(const LuaSignalView&) = delete;
  LuaSignalView& operator=(const LuaSignalView&) = delete;

  void set(std::span<const double> values) const noexcept;  // what s.name reads until the next set
  void push() const;                                         // pushes the userdata `s`
  LuaState& state() const noexcept { return *state_; }

 private:
  std::shared_ptr<LuaState> state_;
  int ref_ = -2;                    // registry reference of the userdata
  const double** current_ = nullptr;  // the userdata's payload: the values s.name reads
};

// A Lua function of the state returning a number. A Lua error, an exhausted budget or a
// non-number, NaN or infinite result throws std::runtime_error naming the function's
// file:line and what it computes (`role`: the signal, e.g. "demons.v.question.r"), with
// Lua's message and traceback.
class LuaSignalFunction final : public SignalFunction {
 public:
  LuaSignalFunction(std::shared_ptr<const LuaFunction> function, std::shared_ptr<const LuaSignalView> view,
                    std::string role = "");
  double evaluate(std::span<const double> signals) const override;
  std::string describe() const override;

 private:
  std::shared_ptr<const LuaFunction> function_;
  std::shared_ptr<const LuaSignalView> view_;
  std::string role_;  // the signal it computes, for messages ("" when unknown)
};

// A Lua policy: function(s) returning a list of A probabilities.
class LuaPolicyFunction final : public PolicyFunction {
 public:
  LuaPolicyFunction(std::shared_ptr<const LuaFunction> function, std::shared_ptr<const LuaSignalView> view,
                    std::string role = "");
  void probabilities(std::span<const double> signals, std::span<Real> probs) const override;
  std::string describe() const override;

 private:
  std::shared_ptr<const LuaFunction> function_;
  std::shared_ptr<const LuaSignalView> view_;
  std::string role_;  // the policy's name, for messages ("" when unknown)
};

}  // namespace horde
