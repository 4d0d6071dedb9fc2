#include "core/learners/traced_weights.h"

#include <algorithm>
#include <stdexcept>

#include "core/learners/checks.h"

namespace horde {

TracedWeights::TracedWeights(std::size_t memory, Real alpha_theta, Real alpha_w, bool with_correction,
                             const TraceParams& trace)
    : theta_(memory),
      w_(with_correction ? memory : 0),
      e_(memory, trace),
      alpha_theta_(alpha_theta),
      alpha_w_(with_correction ? alpha_w : Real(0)),
      with_correction_(with_correction) {}

void TracedWeights::start_episode() {
  Listener l = listener();
  e_.clear(l);
}

void TracedWeights::update(Real delta) {
  e_.accumulate(delta);
  // Every stored entry's true w_k moved by α_w δ scale stored_k: E moves by α_w δ scale Q.
  if (with_correction_) e_dot_w_ += alpha_w_ * delta * static_cast<double>(e_.scale()) * stored_squares_;
  if (++steps_ % kRefreshEvery == 0) refresh();
}

void TracedWeights::refresh() const {
  Listener l = listener();
  e_.flush_all(l);
  if (!with_correction_) return;
  double e_dot_w = 0, squares = 0;
  const Index* idx = e_.indices();
  const Real* s = e_.stored();
  for (std::size_t k = 0; k < e_.size(); ++k) {
    e_dot_w += static_cast<double>(s[k]) * w_[idx[k]];
    squares += static_cast<double>(s[k]) * s[k];
  }
  e_dot_w_ = e_dot_w;
  stored_squares_ = squares;
}

std::span<const Real> TracedWeights::theta_span() const {
  Listener l = listener();
  e_.flush_all(l);
  return theta_;
}

std::span<const Real> TracedWeights::w_span() const {
  Listener l = listener();
  e_.flush_all(l);
  return w_;
}

void TracedWeights::share_weights_of(const TracedWeights& owner) {
  if (owner.with_correction_ != with_correction_)
    throw std::invalid_argument("TracedWeights::share_weights_of: one has a correction vector w, the other not");
  theta_.share(owner.theta_);  // checks the sizes
  if (with_correction_) w_.share(owner.w_);
}

void TracedWeights::set_theta(std::span<const Real> theta) {
  Listener l = listener();
  require_size("set_weights", "weights", theta.size(), theta_.size());
  e_.flush_all(l);
  std::copy(theta.begin(), theta.end(), theta_.begin());
}

}  // namespace horde
