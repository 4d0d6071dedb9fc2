// `horde check` evaluates every function of a compiled config once on a sample state, so that
// what only running would find (a misspelt signal read inside Lua, a Lua error, a policy that
// returns the wrong number of probabilities) is reported at check time with the Lua file:line.
// The sample state is the environment's first time step (seed 0); an environment that is
// played by a driver (soccer_roles) has none, so each signal takes the middle of its declared
// range (0 without one).
#pragma once

#include <exception>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "core/environments/environment.h"
#include "core/horde/model.h"

namespace horde {

// The model's whole signal vector for an environment observation (its first signals) at a
// first step: reward 0, discount 1, then every derived signal in order, as Horde::observe
// computes them. A function that throws is passed to `failed` (its derived signal's index and
// the error) and its signal left 0; without `failed` the error propagates.
std::vector<double> state_signals(const HordeModel& model, std::span<const double> observation,
                                  const std::function<void(std::size_t, const std::exception&)>& failed = {});

// One message per function that failed on the sample state (empty: every function evaluated).
// Resets `env` when it can be (check runs nothing after it).
std::vector<std::string> evaluate_on_sample_state(const HordeModel& model, Environment& env);

}  // namespace horde
