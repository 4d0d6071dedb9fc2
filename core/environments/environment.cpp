#include "core/environments/environment.h"

#include <stdexcept>

#include "core/check.h"

namespace horde {

Environment::Environment(std::string name, SignalTable signals, std::size_t num_actions, std::size_t step_limit)
    : name_(std::move(name)),
      signals_(std::move(signals)),
      num_actions_(num_actions),
      step_limit_(step_limit),
      observation_(signals_.size(), 0.0) {
  require_at_least_one(name_, "num_actions", static_cast<long long>(num_actions));
  time_step_.observation = observation_;
}

const TimeStep& Environment::reset(std::uint64_t seed) {
  rng_ = Rng::stream(seed, name_);
  started_ = true;
  return reset();
}

const TimeStep& Environment::reset() {
  if (!started_) throw std::logic_error(name_ + ": reset() before reset(seed): the random stream has no seed");
  begin_episode(rng_);
  episode_steps_ = 0;
  time_step_.type = StepType::first;
  time_step_.reward = 0;
  time_step_.discount = 1;
  return time_step_;
}

const TimeStep& Environment::step(Index action) {
  if (!started_) throw std::logic_error(name_ + ": step() before reset(seed)");
  if (time_step_.last()) return reset();
  if (action >= num_actions_)
    require_in_range(name_ + ".step", "action", action, 0, static_cast<double>(num_actions_ - 1));
  const Outcome outcome = transition(action, rng_);
  ++episode_steps_;
  const bool cut = outcome.truncated || (step_limit_ > 0 && episode_steps_ >= step_limit_);
  time_step_.type = outcome.terminal || cut ? StepType::last : StepType::mid;
  time_step_.reward = outcome.reward;
  time_step_.discount = outcome.discount;
  return time_step_;
}

}  // namespace horde
