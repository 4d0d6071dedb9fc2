#include "core/environments/random_walk.h"

#include "core/check.h"

namespace horde {

RandomWalk::RandomWalk(const RandomWalkOptions& options)
    : Environment("random_walk", SignalTable({"state"}), 2, 0),
      options_(options),
      start_(options.start == 0 ? (options.states + 1) / 2 : options.start) {
  require_at_least_one("RandomWalk", "states", static_cast<long long>(options.states));
  require_in_range("RandomWalk", "start", static_cast<double>(start_), 1, static_cast<double>(options.states));
}

void RandomWalk::begin_episode(Rng& /*rng: the start is fixed*/) {
  state_ = start_;
  observation()[0] = static_cast<double>(state_);
}

Environment::Outcome RandomWalk::transition(Index action, Rng& /*rng: the walk is deterministic*/) {
  state_ = action == kLeft ? state_ - 1 : state_ + 1;
  observation()[0] = static_cast<double>(state_);
  if (state_ == 0) return {options_.left_reward, 0.0, true};
  if (state_ == options_.states + 1) return {options_.right_reward, 0.0, true};
  return {0.0, 1.0, false};
}

void RandomWalk::observe_state(std::size_t state, std::span<double> signals) const {
  signals[0] = static_cast<double>(state + 1);
}

std::vector<KnownOutcome> RandomWalk::outcomes(std::size_t state, Index action) const {
  if (action == kLeft) {
    if (state == 0) return {{1, std::nullopt, options_.left_reward}};
    return {{1, state - 1, 0}};
  }
  if (state + 1 == options_.states) return {{1, std::nullopt, options_.right_reward}};
  return {{1, state + 1, 0}};
}

}  // namespace horde
