#include "core/environments/baird_counterexample.h"

#include "core/check.h"

namespace horde {

BairdCounterexample::BairdCounterexample(const BairdOptions& options)
    : Environment("baird", SignalTable({"state"}), 2, 0), discount_(options.discount) {
  require_in_range("BairdCounterexample", "discount", options.discount, 0, 1);
}

double BairdCounterexample::feature(std::size_t state, std::size_t k) noexcept {
  constexpr std::size_t lower = kStates - 1, shared = kFeatures - 1;
  if (state == lower) return k == lower ? 1.0 : k == shared ? 2.0 : 0.0;
  return k == state ? 2.0 : k == shared ? 1.0 : 0.0;
}

void BairdCounterexample::features(std::size_t state, SparseVector& phi) {
  phi.clear();
  for (std::size_t k = 0; k < kFeatures; ++k)
    if (const double x = feature(state, k); x != 0) phi.push(static_cast<Index>(k), static_cast<Real>(x));
}

void BairdCounterexample::begin_episode(Rng& rng) {
  state_ = static_cast<std::size_t>(rng.below(kStates));
  observation()[0] = static_cast<double>(state_);
}

Environment::Outcome BairdCounterexample::transition(Index action, Rng& rng) {
  state_ = action == kSolid ? kStates - 1 : static_cast<std::size_t>(rng.below(kStates - 1));
  observation()[0] = static_cast<double>(state_);
  return {0.0, discount_, false};
}

}  // namespace horde
