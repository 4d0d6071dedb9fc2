#include "apps/horde/sample_evaluation.h"

#include <algorithm>
#include <cmath>
#include <exception>

namespace horde {
namespace {

// The environment's signals of the sample state (see the header).
std::vector<double> sample_observation(Environment& env) {
  const SignalTable& table = env.signals();
  try {
    const TimeStep& first = env.reset(0);
    return std::vector<double>(first.observation.begin(), first.observation.end());
  } catch (const std::exception&) {
    std::vector<double> values(table.size(), 0.0);
    for (std::size_t k = 0; k < table.size(); ++k)
      if (const auto r = table.range(k)) values[k] = 0.5 * (r->min + r->max);
    return values;
  }
}

}  // namespace

std::vector<double> state_signals(const HordeModel& model, std::span<const double> observation,
                                  const std::function<void(std::size_t, const std::exception&)>& failed) {
  std::vector<double> signals(model.signal_names().size(), 0.0);
  std::copy(observation.begin(), observation.begin() + static_cast<std::ptrdiff_t>(model.environment_signals()),
            signals.begin());
  signals[model.discount_signal()] = 1;
  const std::size_t first = model.first_derived_signal();
  const auto& derived = model.derived_signals();
  for (std::size_t s = 0; s < derived.size(); ++s) {
    if (derived[s].constant) signals[first + s] = *derived[s].constant;
    if (!derived[s].function) continue;
    try {
      signals[first + s] = derived[s].function->evaluate(signals);
    } catch (const std::exception& e) {
      if (!failed) throw;
      failed(s, e);
    }
  }
  return signals;
}

std::vector<std::string> evaluate_on_sample_state(const HordeModel& model, Environment& env) {
  std::vector<std::string> problems;
  const auto& derived = model.derived_signals();
  const std::vector<double> signals =
      state_signals(model, sample_observation(env), [&](std::size_t s, const std::exception& e) {
        const std::string what = e.what();  // a Lua function's message names its signal already
        problems.push_back(what.find(derived[s].name) != std::string::npos ? what
                                                                           : "signal '" + derived[s].name + "': " + what);
      });
  std::vector<Real> probabilities(model.actions());
  for (const CompiledPolicy& p : model.policies()) {
    if (!p.decl.function) continue;
    try {
      p.decl.function->probabilities(signals, probabilities);
      double sum = 0;
      bool negative = false;
      for (const Real x : probabilities) sum += static_cast<double>(x), negative = negative || x < 0;
      if (negative || std::abs(sum - 1) > 1e-4)
        problems.push_back("policy '" + p.decl.name + "': " + p.decl.function->describe() +
                           " returned probabilities that are not a distribution (sum " + std::to_string(sum) +
                           (negative ? ", some negative" : "") + ")");
    } catch (const std::exception& e) {
      problems.push_back("policy '" + p.decl.name + "': " + e.what());
    }
  }
  return problems;
}

}  // namespace horde
