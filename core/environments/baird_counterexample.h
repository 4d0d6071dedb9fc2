// Baird's counterexample (Sutton & Barto 2nd ed., section 11.2, figure 11.1): seven states, two
// actions. "dashed" moves to one of the upper states 0..5 uniformly at random, "solid" moves to
// the lower state 6. Reward 0 everywhere, gamma 0.99 every step, no terminal: a continuing task,
// so no step is ever last. The book's behaviour (dashed 6/7, solid 1/7) has the uniform state
// distribution from any state, so episodes start in a uniformly drawn state. The book numbers the
// states 1..7; here they are 0..6 (state 6 is the book's state 7).
//
// Observation: one signal, "state", in 0..6.
#pragma once

#include <cstddef>

#include "core/environments/environment.h"
#include "core/sparse_vector.h"

namespace horde {

struct BairdOptions {
  double discount = 0.99;  // the task's gamma, reported on every step
};

class BairdCounterexample : public Environment {
 public:
  static constexpr Index kDashed = 0;          // action: to a uniformly drawn upper state 0..5
  static constexpr Index kSolid = 1;           // action: to the lower state 6
  static constexpr std::size_t kStates = 7;    // states 0..6
  static constexpr std::size_t kFeatures = 8;  // length of the book's feature vectors
  static constexpr double kDashedProbability = 6.0 / 7.0;  // the book's behaviour policy

  explicit BairdCounterexample(const BairdOptions& options = {});
  bool checkpointable() const noexcept override { return true; }  // save() and load() work

  std::size_t state() const noexcept { return state_; }  // current state, 0..6
  // Entry k of the book's feature vector for state s: upper state i has 2 at i and 1 at 7;
  // the lower state has 1 at 6 and 2 at 7 (0-based indices).
  static double feature(std::size_t state, std::size_t k) noexcept;
  // Writes the non-zero entries of state's feature vector into phi (capacity >= 2).
  static void features(std::size_t state, SparseVector& phi);

 private:
  void begin_episode(Rng& rng) override;
  Outcome transition(Index action, Rng& rng) override;
  void save_state(StateWriter& out) const override;  // the position (see Environment::save)
  void load_state(StateReader& in) override;

  double discount_;
  std::size_t state_ = 0;
};

}  // namespace horde
