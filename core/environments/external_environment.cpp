#include "core/environments/external_environment.h"

#include <stdexcept>

namespace horde {
namespace {

// The signal table of the options, checked: at least one signal, each range with min < max.
SignalTable signal_table(const ExternalOptions& o) {
  if (o.signals.empty()) throw std::invalid_argument("signals: an external environment needs at least one signal");
  if (o.actions < 1) throw std::invalid_argument("actions: expected at least 1");
  std::vector<std::string> names;
  std::vector<std::optional<SignalRange>> ranges;
  for (const ExternalSignal& s : o.signals) {
    if (s.range && !(s.range->min < s.range->max))
      throw std::invalid_argument("signals: '" + s.name + "': min " + std::to_string(s.range->min) +
                                  " must be below max " + std::to_string(s.range->max));
    names.push_back(s.name);
    ranges.push_back(s.range);
  }
  return SignalTable(std::move(names), std::move(ranges));  // checks names: non-empty, distinct
}

}  // namespace

ExternalEnvironment::ExternalEnvironment(const ExternalOptions& options)
    : Environment("external", signal_table(options), options.actions, 0) {}

void ExternalEnvironment::begin_episode(Rng&) {
  throw std::logic_error("the external environment is driven from outside (horde.Horde.start/step in Python, or "
                         "Horde::begin/step(time_step)); it has no reset() of its own");
}

Environment::Outcome ExternalEnvironment::transition(Index, Rng&) {
  throw std::logic_error("the external environment is driven from outside (horde.Horde.step in Python, or "
                         "Horde::step(time_step)); it has no step() of its own");
}

}  // namespace horde
