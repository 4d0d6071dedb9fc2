#include "core/learners/held_features.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/learners/changed_positions.h"
#include "core/learners/traced_weights.h"
#include "core/prefetch.h"

namespace horde {

bool HeldFeatures::matches(const SparseVector& phi) const noexcept {
  const std::size_t n = phi.size();
  return n == size_ && n != 0 && std::memcmp(phi.indices(), index_.data(), n * sizeof(Index)) == 0 &&
         std::memcmp(phi.values(), x_.data(), n * sizeof(Real)) == 0;
}

void HeldFeatures::reserve(std::size_t n) {
  if (n <= index_.size()) return;
  index_.resize(n);
  x_.resize(n, Real(0));
  entry_.resize(n);
  changed_.resize(n + 16);  // changed_positions() stores whole chunks
  source_.resize(n);
  entered_.reserve(n);
}

void HeldFeatures::restart() noexcept {
  size_ = next_size_ = 0;
  h_ = g_ = c_ = d_ = 0;
  sums_ = Sums{};
  x_min_ = kNoValue;
  x_min_count_ = 0;
  floor_ = kNoValue;  // no entry of P has had an add
  changed_count_ = 0;
  entered_.clear();
}

bool HeldFeatures::hold(TracedWeights& tw, const SparseVector& phi) {
  if (tw.e_.kind() != TraceKind::accumulating) return false;
  prepare(tw, phi);
  double theta_phi;  // not needed: move() sums it
  if (!next_is_holdable(tw, phi, theta_phi)) {
    release_all(tw);
    return false;
  }
  return move(tw, phi);
}

void HeldFeatures::release_all(TracedWeights& tw) {
  for (std::size_t k = 0; k < size_; ++k)
    if (x_[k] != 0) leave(tw, k, sums_);
  restart();
}

void HeldFeatures::prepare(const TracedWeights& tw, const SparseVector& next) {
  const std::size_t n = size_, m = next.size();
  reserve(std::max(n, m));
  const Index* idx = next.indices();
  const Real* val = next.values();
  const Index* held = index_.data();
  const Real* x = x_.data();
  std::uint32_t* changed = changed_.data();
  const std::size_t common = std::min(n, m);
  std::size_t count = changed_positions(held, x, idx, val, common, changed);
  for (std::size_t k = common; k < std::max(n, m); ++k) changed[count++] = static_cast<std::uint32_t>(k);
  changed_count_ = count;
  next_size_ = m;
  // What next_is_holdable() and move() read: the v, w and trace slots of the entries that
  // enter (cache misses, overlapped with the step's work), and the slots of those that leave
  // (their v and w are still in cache: they were read when they entered, a few steps ago).
  const Real* theta = tw.theta_.data();
  const Real* w = tw.with_correction_ ? tw.w_.data() : nullptr;
  for (std::size_t c = 0; c < count; ++c) {
    const std::uint32_t k = changed[c];
    if (k < m) {
      prefetch_for_read(theta + idx[k]);
      tw.e_.prefetch(idx[k]);
      if (w) prefetch_for_read(w + idx[k]);
    }
    if (k < n) tw.e_.prefetch(held[k]);
  }
}

bool HeldFeatures::next_is_holdable(const TracedWeights& tw, const SparseVector& next, double& theta_next) {
  if (next.size() != next_size_) return false;
  double sum = sums_.theta_p;
  for (std::size_t c = 0; c < changed_count_; ++c) {
    const std::uint32_t k = changed_[c];
    if (k < size_) sum -= x_[k] * theta_of(tw, k);
    source_[c] = -1;
    if (k >= next_size_) continue;
    const Real x = next.value(k);
    if (!(x > 0) || !std::isfinite(x)) return false;
    const Index i = next.index(k);
    double pending;
    double theta;
    if (tw.e_.holdable(i, pending) >= 0) {
      theta = tw.theta_[i] + static_cast<Real>(tw.alpha_theta_ * pending);  // as TracedWeights::theta_at()
    } else {
      // Held already (or staged with this step's held entries): fine when it is held at a
      // position that leaves, which releases it before it enters here; else i would be in
      // next twice.
      source_[c] = leaving_position(i);
      if (source_[c] < 0) return false;
      theta = theta_of(tw, static_cast<std::size_t>(source_[c]));
    }
    sum += static_cast<double>(x) * theta;
  }
  theta_next = sum;
  return true;
}

std::int32_t HeldFeatures::leaving_position(Index i) const noexcept {
  for (std::size_t c = 0; c < changed_count_; ++c) {
    const std::uint32_t k = changed_[c];
    if (k < size_ && index_[k] == i && x_[k] != 0) return static_cast<std::int32_t>(k);
  }
  return -1;
}

void HeldFeatures::add(TracedWeights& tw, Real c) {
  // The entries that entered since the last add() were not in the last step's φ: those still
  // absent join the trace now, and those below the threshold after this step's decay are dead,
  // so that their add restarts from 0, as LazyTrace::add() does for an untouched entry.
  LazyTrace& e = tw.e_;
  const Real dead_below = e.dead_below();
  for (const std::uint32_t k : entered_) {
    Entry& entry = entry_[k];
    if (!entry.fresh) continue;  // left (and maybe entered again) since: seen once
    entry.fresh = false;
    if (entry.unborn) {
      e.stage_held(index_[k]);
      entry.unborn = false;
      continue;
    }
    const double x = x_[k];
    const double stored = entry.base + x * h_;
    if (!(std::abs(static_cast<Real>(stored)) < dead_below)) continue;
    entry.base -= stored;  // stored = 0 from here
    if (tw.with_correction_) tw.e_dot_w_ -= stored * tw.w_[index_[k]];  // w_k exact: nothing accumulated since it entered
    tw.stored_squares_ -= stored * stored;
    sums_.xs -= x * stored;
  }
  entered_.clear();
  const double h = static_cast<double>(c) * static_cast<double>(e.inverse_scale());  // each stored_k grows by x_k·h
  tw.e_dot_w_ += h * sums_.w_p;                            // Σ Δstored_k·w_k
  tw.stored_squares_ += (2 * sums_.xs + h * sums_.xx) * h;  // Σ (s_k + x_k h)² − s_k²
  sums_.xs += h * sums_.xx;
  h_ += h;
  floor_ = static_cast<double>(x_min_) * h;
  ++held_steps_;
}

bool HeldFeatures::survives_decay(const TracedWeights& tw, Real factor) const noexcept {
  return !(static_cast<Real>(floor_) < tw.e_.dead_below_after(factor));
}

void HeldFeatures::shifted(Real by, double sum_before) noexcept {
  const double up = by, down = 1 / up;  // powers of two: every product below is exact
  for (std::size_t k = 0; k < size_; ++k) {
    Entry& entry = entry_[k];
    entry.base *= up;
    entry.s_mark = (entry.s_mark - sum_before) * down;  // as LazyTrace::shift_storage() moves the marks
  }
  h_ *= up;
  sums_.xs *= up;
  floor_ *= up;
}

bool HeldFeatures::settle_is_safe(const TracedWeights& tw) const noexcept {
  // A margin below the floor: the held values become floats when released, rounded either way.
  return tw.e_.evicts_only_below(static_cast<Real>(floor_ * (1 - 0x1p-20)));
}

double HeldFeatures::along_e(const TracedWeights& tw, std::size_t k) const noexcept {
  const Entry& entry = entry_[k];
  return entry.base * (tw.e_.sum() - entry.s_mark) + x_[k] * (g_ - entry.g_mark);
}

Real HeldFeatures::theta_change(const TracedWeights& tw, std::size_t k, double along) const noexcept {
  return static_cast<Real>(tw.alpha_theta_ * along - x_[k] * (c_ - entry_[k].c_mark));
}

double HeldFeatures::theta_of(const TracedWeights& tw, std::size_t k) const {
  return tw.theta_[index_[k]] + theta_change(tw, k, along_e(tw, k));
}

void HeldFeatures::updated(TracedWeights& tw, Real delta) {
  const double a = static_cast<double>(delta) * static_cast<double>(tw.e_.scale());  // S grew by a
  g_ += a * h_;
  sums_.theta_p += tw.alpha_theta_ * a * sums_.xs;
  sums_.w_p += tw.alpha_w_ * a * sums_.xs;
}

void HeldFeatures::correct_w(TracedWeights& tw, double amount) {
  d_ += amount;
  sums_.w_p -= amount * sums_.xx;
  tw.e_dot_w_ -= amount * sums_.xs;  // Σ stored_k·Δw_k
}

void HeldFeatures::correct_theta(double amount) {
  c_ += amount;
  sums_.theta_p -= amount * sums_.xx;
}

bool HeldFeatures::move(TracedWeights& tw, const SparseVector& next) {
  Sums change;  // in registers through the loops, added once
  for (std::size_t c = 0; c < changed_count_; ++c)
    if (changed_[c] < size_) leave(tw, changed_[c], change);
  size_ = std::max(size_, next_size_);  // vacant positions in between until every new entry is in
  for (std::size_t c = 0; c < changed_count_; ++c) {
    const std::uint32_t k = changed_[c];
    if (k >= next_size_) continue;
    if (!enter(tw, k, next.index(k), next.value(k), change)) {  // an index twice in next
      sums_ += change;
      release_all(tw);
      return false;
    }
  }
  sums_ += change;
  size_ = next_size_;
  changed_count_ = 0;
  if (size_ == 0) {
    restart();
    return false;
  }
  if (x_min_count_ == 0) recount_x_min();  // the last of the smallest values left
  return true;
}

void HeldFeatures::recount_x_min() noexcept {
  Real x_min = kNoValue;
  for (std::size_t k = 0; k < size_; ++k) x_min = std::min(x_min, x_[k]);
  std::size_t count = 0;
  for (std::size_t k = 0; k < size_; ++k) count += x_[k] == x_min;
  x_min_ = x_min;
  x_min_count_ = count;
}

void HeldFeatures::bring_up_to_date(TracedWeights& tw, std::size_t k) {
  Entry& entry = entry_[k];
  const Index i = index_[k];
  const double along = along_e(tw, k);
  tw.theta_[i] += theta_change(tw, k, along);
  if (tw.with_correction_) tw.w_[i] += static_cast<Real>(tw.alpha_w_ * along - x_[k] * (d_ - entry.d_mark));
  entry.s_mark = tw.e_.sum();
  entry.g_mark = g_;
  entry.c_mark = c_;
  entry.d_mark = d_;
}

void HeldFeatures::leave(TracedWeights& tw, std::size_t k, Sums& sums) {
  bring_up_to_date(tw, k);
  Entry& entry = entry_[k];
  const Index i = index_[k];
  const double x = x_[k];
  const double stored = entry.base + x * h_;
  entry.fresh = false;
  entry.unborn = false;  // if it was, H has not moved since it entered: stored is 0, and it is absent again
  tw.e_.release(i, static_cast<Real>(stored));
  sums.theta_p -= x * tw.theta_[i];
  if (tw.with_correction_) sums.w_p -= x * tw.w_[i];
  sums.xs -= x * stored;
  sums.xx -= x * x;
  if (x_[k] == x_min_) --x_min_count_;
  x_[k] = 0;
}

bool HeldFeatures::enter(TracedWeights& tw, std::size_t k, Index i, Real x, Sums& sums) {
  const Real stored = tw.e_.holdable(i);
  if (!(stored >= 0)) return false;
  TracedWeights::Listener listener = tw.listener();
  const bool in_trace = tw.e_.hold(i, listener);  // v_i, w_i exact from here
  Entry& entry = entry_[k];
  const double xd = x;
  entry.base = static_cast<double>(stored) - xd * h_;
  entry.s_mark = tw.e_.sum();
  entry.g_mark = g_;
  entry.c_mark = c_;
  entry.d_mark = d_;
  entry.unborn = !in_trace;
  if (!entry.fresh) entered_.push_back(static_cast<std::uint32_t>(k));
  entry.fresh = true;
  index_[k] = i;
  x_[k] = x;
  if (x < x_min_) {
    x_min_ = x;
    x_min_count_ = 0;
  }
  if (x == x_min_) ++x_min_count_;
  sums.theta_p += xd * tw.theta_[i];
  if (tw.with_correction_) sums.w_p += xd * tw.w_[i];
  sums.xs += xd * stored;
  sums.xx += xd * xd;
  return true;
}

}  // namespace horde
