// LazyTrace's renormalisation (lazy_trace_decay.h explains it).
#include <algorithm>
#include <cmath>

#include "core/learners/lazy_trace.h"

namespace horde {

void LazyTrace::restart_scale_and_sum() noexcept {
  scale_ = inverse_scale_ = 1;
  dead_below_ = params_.threshold;
  accumulated_ = 0;
  set_uniform_marks(0);
  steps_since_reset_ = 0;
}

void LazyTrace::renormalise_storage() noexcept {
  histogram_.clear();
  for (std::size_t k = 0; k < stored_.size(); ++k) {
    stored_[k] *= scale_;
    count(bin_of(stored_[k]), +1);
  }
  scale_ = 1;
}

bool LazyTrace::shift_bins(Real scale, int& low, int& high, int& p) const noexcept {
  if (!(scale > 0) || !std::isfinite(scale)) return false;
  p = std::ilogb(scale);  // scale = m·2^p, 1 <= m < 2
  // Times 2^p, a value moves by p·16 bins, as long as it stays in the bins of normal finite
  // values [16, 4080) (doubles: those of float range); zero, subnormals, NaN and the clamped
  // ends do not, so they must not be present.
  using H = TraceHistogram;
  low = histogram_.lowest_bin_reaching(1);
  high = histogram_.lowest_bin_reaching(index_.size());  // lowest, highest in use
  const int by = p * H::kBinsPerOctave;
  return !(p < -126 || p > 127 || std::min(low, low + by) < H::kFirstNormal || std::max(high, high + by) >= H::kFirstNonFinite);
}

Real LazyTrace::shift_storage() noexcept {
  int low, high, p;
  if (!shift_bins(scale_, low, high, p)) return 0;
  const int by = p * TraceHistogram::kBinsPerOctave;
  // stored *= 2^p and scale *= 2^-p keep every e_i = scale·stored; (S − mark) *= 2^-p keeps
  // every pending stored·(S − mark). All exact: powers of two, results in the normal range.
  const Real up = std::ldexp(Real(1), p);
  for (Real& v : stored_) v *= up;
  scale_ = std::ldexp(scale_, -p);
  const double down = std::ldexp(1.0, -p);
  const double sum = accumulated_;
  if (nothing_pending_) {
    std::fill(mark_.begin(), mark_.end(), 0.0);
  } else {
    for (double& m : mark_) m = (m - sum) * down;
  }
  if (uniform_marks_) uniform_mark_ = (uniform_mark_ - sum) * down;
  accumulated_ = 0;
  steps_since_reset_ = 0;
  histogram_.shift(low, high, by);
  return up;
}


}  // namespace horde
