// Checkpoints of the environments: Environment's time step and random stream, then each
// built-in environment's position. Each lists its members once in `fields`, so that save and
// load read and write the same values in the same order.
#include "core/environments/baird_counterexample.h"
#include "core/environments/continuous_grid_world.h"
#include "core/environments/environment.h"
#include "core/environments/mountain_car.h"
#include "core/environments/random_walk.h"
#include "core/horde/state_archive.h"

namespace horde {
namespace {

template <class A, class TS>
void time_step_fields(A& a, TS& ts) {
  a.io(ts.type);
  a.io(ts.reward);
  a.io(ts.discount);
}

}  // namespace

void Environment::save(StateWriter& out) const {
  if (!checkpointable())
    throw CheckpointError("environment '" + name_ + "' cannot be checkpointed (it does not save its state)");
  out.section("environment " + name_);
  out.io(observation_);
  time_step_fields(out, time_step_);
  out.io(rng_);
  out.io(static_cast<std::uint64_t>(episode_steps_));
  out.io(started_);
  save_state(out);
}

void Environment::load(StateReader& in) {
  if (!checkpointable())
    throw CheckpointError("environment '" + name_ + "' cannot be checkpointed (it does not save its state)");
  in.section("environment " + name_);
  in.expect(observation_.size(), "observation signals");
  in.bytes(observation_.data(), observation_.size() * sizeof(double));  // in place: time_step_ views it
  time_step_fields(in, time_step_);
  time_step_.observation = observation_;
  in.io(rng_);
  std::uint64_t steps = 0;
  in.io(steps);
  episode_steps_ = static_cast<std::size_t>(steps);
  in.io(started_);
  load_state(in);
}

void Environment::save_state(StateWriter&) const {
  throw CheckpointError("environment '" + name_ + "' cannot be checkpointed (it does not save its state)");
}

void Environment::load_state(StateReader&) {
  throw CheckpointError("environment '" + name_ + "' cannot be checkpointed (it does not save its state)");
}

void RandomWalk::save_state(StateWriter& out) const { out.io(static_cast<std::uint64_t>(state_)); }

void RandomWalk::load_state(StateReader& in) {
  std::uint64_t s = 0;
  in.io(s);
  if (s > options_.states + 1) in.fail("random walk state " + std::to_string(s) + " out of range");
  state_ = static_cast<std::size_t>(s);
}

void BairdCounterexample::save_state(StateWriter& out) const { out.io(static_cast<std::uint64_t>(state_)); }

void BairdCounterexample::load_state(StateReader& in) {
  std::uint64_t s = 0;
  in.io(s);
  if (s >= kStates) in.fail("Baird state " + std::to_string(s) + " out of range");
  state_ = static_cast<std::size_t>(s);
}

void MountainCar::save_state(StateWriter& out) const {
  out.io(position_);
  out.io(velocity_);
}

void MountainCar::load_state(StateReader& in) {
  in.io(position_);
  in.io(velocity_);
}

void ContinuousGridWorld::save_state(StateWriter& out) const {
  out.io(x_);
  out.io(y_);
}

void ContinuousGridWorld::load_state(StateReader& in) {
  in.io(x_);
  in.io(y_);
}

}  // namespace horde
