// An environment whose time steps come from outside the Horde (a Python simulator, any
// stream a program feeds through Horde::begin and Horde::step(ts)): the config declares its
// signals (names, and ranges where known, so a tile coder needs none) and its number of
// actions, so that loading, checking and compiling work as for any environment. It has no
// dynamics of its own: its reset()/step() throw std::logic_error saying who drives it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/environments/environment.h"

namespace horde {

// One declared signal of an external environment.
struct ExternalSignal {
  std::string name;                  // the observation slot's name
  std::optional<SignalRange> range;  // the values it takes, if declared (min < max)
};

struct ExternalOptions {
  std::vector<ExternalSignal> signals;  // the observation layout, in slot order (>= 1)
  std::size_t actions = 1;              // discrete actions 0..actions-1 (>= 1)
};

class ExternalEnvironment final : public Environment {
 public:
  // std::invalid_argument naming the parameter when the options are unusable.
  explicit ExternalEnvironment(const ExternalOptions& options);
  bool driven_from_outside() const noexcept override { return true; }

 private:
  void begin_episode(Rng& rng) override;              // throws: the caller drives the Horde
  Outcome transition(Index action, Rng& rng) override;  // throws likewise
};

}  // namespace horde
