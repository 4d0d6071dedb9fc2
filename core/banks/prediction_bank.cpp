#include "core/banks/prediction_bank.h"

#include <algorithm>
#include <bit>
#include <numeric>
#include <stdexcept>
#include <string>

#include "core/banks/row_kernels.h"
#include "core/check.h"

namespace horde {
namespace {


// Floats between the starts of two weight rows: D rounded up to a cache line (64 bytes, so
// that rows start aligned for the vector loops), and up to whole pages when that costs less
// than 1/16 more (1000 demons: 4096 bytes instead of 4000, so a row is one page, not two).
constexpr std::size_t kLine = kCacheLine / sizeof(Real);  // weights per cache line

std::size_t row_stride(std::size_t demons) {
  constexpr std::size_t kPage = 4096 / sizeof(Real);
  const std::size_t lined = (demons + kLine - 1) / kLine * kLine;
  const std::size_t paged = (demons + kPage - 1) / kPage * kPage;
  return lined >= kPage / 2 && (paged - lined) * 16 < paged ? paged : lined;
}

std::size_t total(const std::vector<std::size_t>& sizes) {
  return std::accumulate(sizes.begin(), sizes.end(), std::size_t{0});
}

void validate(const PredictionBankParams& p) {
  require_at_least_one("PredictionBank", "memory", static_cast<long long>(p.memory));
  require_at_least_one("PredictionBank", "trace columns", static_cast<long long>(p.column_sizes.size()));
  for (std::size_t k = 0; k < p.column_sizes.size(); ++k)
    require_at_least_one("PredictionBank", "demons of column " + std::to_string(k),
                         static_cast<long long>(p.column_sizes[k]));
  const std::size_t D = total(p.column_sizes);
  if (p.alpha.size() != D)
    throw InvalidParameter("PredictionBank: alpha has " + std::to_string(p.alpha.size()) + " entries: expected " +
                           std::to_string(D) + " (one per demon)");
  for (std::size_t d = 0; d < D; ++d) require_positive("PredictionBank", "alpha[" + std::to_string(d) + "]", p.alpha[d]);
  if (p.kind == PredictionKind::gtd) {
    if (p.alpha_w.size() != D)
      throw InvalidParameter("PredictionBank: alpha_w has " + std::to_string(p.alpha_w.size()) +
                             " entries: expected " + std::to_string(D) + " (one per demon)");
    for (std::size_t d = 0; d < D; ++d)
      require_non_negative("PredictionBank", "alpha_w[" + std::to_string(d) + "]", p.alpha_w[d]);
  }
}

}  // namespace

PredictionBank::PredictionBank(const PredictionBankParams& params)
    : params_((validate(params), params)),
      memory_(params.memory),
      demons_(total(params.column_sizes)),
      stride_(row_stride(demons_)),
      v_(params.memory * stride_),
      w_(params.kind == PredictionKind::gtd ? params.memory * stride_ : 0),
      trace_(params.memory, params.column_sizes.size(), params.trace,
             params.update == BankUpdate::lazy ? kRing - 1 : 0) {
  const std::size_t K = params.column_sizes.size(), D = demons_;
  first_.assign(K + 1, 0);
  for (std::size_t k = 0; k < K; ++k) first_[k + 1] = first_[k] + params.column_sizes[k];
  column_.resize(D);
  for (std::size_t k = 0; k < K; ++k) std::fill(column_.begin() + first_[k], column_.begin() + first_[k + 1], k);
  for (auto* buffer : {&pred_, &pred_next_, &delta_, &ew_, &wphi_, &scaled_v_, &scaled_w_}) buffer->assign(D, 0);
  decay_.assign(K, 0);
  add_.assign(K, 0);
  follow_on_.assign(K, 0);
  rho_prev_.assign(K, 0);
  if (lazy()) {
    pending_v_.assign(kRing * stride_, 0);
    if (gtd()) {
      pending_w_.assign(kRing * stride_, 0);
      corr_.assign(D, 0);
      squares_.assign(K, 0);
    }
    live_slots_.reserve(kRing);
    used_slots_.reserve(kRing);
  }
}

void PredictionBank::start_episode() noexcept {
  if (lazy()) {
    flush();
    std::fill(corr_.begin(), corr_.end(), Real(0));
  }
  trace_.clear();
  std::fill(follow_on_.begin(), follow_on_.end(), Real(0));
  std::fill(rho_prev_.begin(), rho_prev_.end(), Real(0));
}

// ---- reading weights ----

Real PredictionBank::true_weight(const ZeroedArray<Real>& m, const LineAlignedVector<Real>& pending, std::size_t i,
                                 std::size_t d) const noexcept {
  const Real stored = m[i * stride_ + d];
  const std::int32_t j = trace_.position(static_cast<Index>(i));
  if (j < 0) return stored;
  const auto e = static_cast<std::size_t>(j);
  const Real s = trace_.stored()[e * columns() + column_[d]];
  if (s == 0) return stored;
  return stored + s * pending[ring_slot(trace_.reported()[e]) * stride_ + d];
}

Real PredictionBank::weight(std::size_t i, std::size_t d) const noexcept {
  return lazy() ? true_weight(v_, pending_v_, i, d) : v_[i * stride_ + d];
}

void PredictionBank::set_weight(std::size_t i, std::size_t d, Real value) {
  if (i >= memory_ || d >= demons_) throw std::out_of_range("PredictionBank::set_weight: row or demon out of range");
  // Without a trace entry no update is pending on row i, so v̂[i, d] is the true weight.
  if (trace_.position(static_cast<Index>(i)) >= 0)
    throw std::logic_error("PredictionBank::set_weight: feature " + std::to_string(i) + " is in the trace");
  v_[i * stride_ + d] = value;
}

Real PredictionBank::correction_weight(std::size_t i, std::size_t d) const noexcept {
  if (!gtd()) return 0;
  return lazy() ? true_weight(w_, pending_w_, i, d) : w_[i * stride_ + d];
}

void PredictionBank::sum_rows(const ZeroedArray<Real>& m, const SparseVector& phi, std::size_t d0, std::size_t d1,
                              Real* out) const noexcept {
  std::fill(out + d0, out + d1, Real(0));
  for (std::size_t p = 0; p < phi.size(); ++p)
    row::add_scaled_row(out + d0, m.data() + static_cast<std::size_t>(phi.index(p)) * stride_ + d0, phi.value(p), d1 - d0);
}

void PredictionBank::sum_true_rows(const ZeroedArray<Real>& m, const LineAlignedVector<Real>& pending,
                                   const SparseVector& phi, std::size_t d0, std::size_t d1, const std::uint8_t* skip,
                                   Real* out) const noexcept {
  const std::size_t S = stride_, K = columns();
  const Real* stored = trace_.stored();
  const std::uint64_t* reported = trace_.reported();
  for (std::size_t p = 0; p < phi.size(); ++p) {
    if (skip && skip[p]) continue;
    const Index i = phi.index(p);
    const Real* row = m.data() + static_cast<std::size_t>(i) * S;
    const Real x = phi.value(p);
    const std::int32_t j = trace_.position(i);
    if (j < 0) {
      row::add_scaled_row(out + d0, row + d0, x, d1 - d0);
      continue;
    }
    const auto e = static_cast<std::size_t>(j);
    const Real* pend = pending.data() + ring_slot(reported[e]) * S;
    for (std::size_t k = column_[d0]; k < K && first_[k] < d1; ++k) {
      const std::size_t lo = std::max(d0, first_[k]), hi = std::min(d1, first_[k + 1]);
      const Real s = stored[e * K + k];
      if (s == 0) {
        row::add_scaled_row(out + lo, row + lo, x, hi - lo);
      } else {
        row::add_true_row(out + lo, row + lo, x, s, pend + lo, hi - lo);
      }
    }
  }
}

void PredictionBank::predict(const SparseVector& phi, Real* out) const noexcept {
  if (lazy()) {
    std::fill(out, out + demons_, Real(0));
    sum_true_rows(v_, pending_v_, phi, 0, demons_, nullptr, out);
  } else {
    sum_rows(v_, phi, 0, demons_, out);
  }
}

Real PredictionBank::predict(const SparseVector& phi, std::size_t d) const noexcept {
  Real sum = 0;
  for (std::size_t p = 0; p < phi.size(); ++p) sum += phi.value(p) * weight(phi.index(p), d);
  return sum;
}

// ---- one step ----

void PredictionBank::update(const SparseVector& phi, const SparseVector& phi_next, const ColumnStep* steps,
                            const Real* reward, const Real* z) {
  update_trace(phi, steps);
  update_demons(0, demons_, phi, phi_next, steps, reward, z);
}

void PredictionBank::update_trace(const SparseVector& phi, const ColumnStep* steps) {
  for (std::size_t k = 0; k < columns(); ++k) {
    const ColumnStep& s = steps[k];
    switch (params_.kind) {
      case PredictionKind::td:  // e = γλe + Iφ
        decay_[k] = s.gamma * s.lambda;
        add_[k] = s.interest;
        break;
      case PredictionKind::gtd:  // e = ρ(Iφ + γλe)
        decay_[k] = s.rho * s.gamma * s.lambda;
        add_[k] = s.rho * s.interest;
        break;
      case PredictionKind::emphatic: {  // F = ρ_{t-1}γF + I;  M = λI + (1-λ)F;  e = ρ(γλe + Mφ)
        follow_on_[k] = rho_prev_[k] * s.gamma * follow_on_[k] + s.interest;
        const Real emphasis = s.lambda * s.interest + (1 - s.lambda) * follow_on_[k];
        rho_prev_[k] = s.rho;
        decay_[k] = s.rho * s.gamma * s.lambda;
        add_[k] = s.rho * emphasis;
        break;
      }
    }
  }
  trace_.decay_and_add(decay_.data(), phi, add_.data());
  if (lazy()) lazy_bookkeeping();
}

std::size_t PredictionBank::part_begin(std::size_t part, std::size_t parts) const noexcept {
  if (part >= parts) return demons_;
  const std::size_t even = demons_ * part / parts;
  return std::min(demons_, (even + kLine / 2) / kLine * kLine);  // the nearest line boundary
}

void PredictionBank::update_demons(std::size_t d0, std::size_t d1, const SparseVector& phi,
                                   const SparseVector& phi_next, const ColumnStep* steps, const Real* reward,
                                   const Real* z) {
  if (d0 >= d1) return;
  if (lazy()) {
    lazy_demons(d0, d1, phi, phi_next, steps, reward, z);
  } else {
    eager_demons(d0, d1, phi, phi_next, steps, reward, z);
  }
}

void PredictionBank::eager_demons(std::size_t d0, std::size_t d1, const SparseVector& phi,
                                  const SparseVector& phi_next, const ColumnStep* steps, const Real* reward,
                                  const Real* z) {
  const std::size_t S = stride_, K = columns();
  const bool g = gtd();
  sum_rows(v_, phi, d0, d1, pred_.data());
  sum_rows(v_, phi_next, d0, d1, pred_next_.data());
  if (g) sum_rows(w_, phi, d0, d1, wphi_.data());
  for (std::size_t d = d0; d < d1; ++d) {
    const Real gn = steps[column_[d]].gamma_next;
    const Real c = trace_.scale(column_[d]);
    delta_[d] = reward[d] + (1 - gn) * z[d] + gn * pred_next_[d] - pred_[d];
    scaled_v_[d] = params_.alpha[d] * delta_[d] * c;  // as the reference: (αδ)·scale times stored
    if (g) {
      scaled_w_[d] = params_.alpha_w[d] * delta_[d] * c;
      ew_[d] = 0;
    }
  }

  // One fused pass over the trace: eᵀw from the old w, then v += αδe and w += α_wδe.
  const Index* idx = trace_.indices();
  const Real* stored = trace_.stored();
  const std::size_t k_end = column_[d1 - 1] + 1;
  for (std::size_t j = 0; j < trace_.size(); ++j) {
    Real* vrow = v_.data() + static_cast<std::size_t>(idx[j]) * S;
    Real* wrow = g ? w_.data() + static_cast<std::size_t>(idx[j]) * S : nullptr;
    for (std::size_t k = column_[d0]; k < k_end; ++k) {
      const Real s = stored[j * K + k];
      if (s == 0) continue;
      const std::size_t lo = std::max(d0, first_[k]), hi = std::min(d1, first_[k + 1]);
      if (g) {
        row::trace_pair(vrow + lo, wrow + lo, ew_.data() + lo, scaled_v_.data() + lo, scaled_w_.data() + lo, s, hi - lo);
      } else {
        row::add_coefficients(vrow + lo, scaled_v_.data() + lo, s, hi - lo);
      }
    }
  }
  if (!g) return;

  // Gradient corrections: v -= α_v γ'(1-λ')(eᵀw) φ',  w -= α_w (wᵀφ) φ.
  for (std::size_t d = d0; d < d1; ++d) {
    const ColumnStep& s = steps[column_[d]];
    const Real ew = trace_.scale(column_[d]) * ew_[d];
    scaled_v_[d] = -(params_.alpha[d] * s.gamma_next * (1 - s.lambda_next) * ew);
    scaled_w_[d] = -params_.alpha_w[d] * wphi_[d];
  }
  for (std::size_t p = 0; p < phi_next.size(); ++p)
    row::add_coefficients(v_.data() + static_cast<std::size_t>(phi_next.index(p)) * S + d0, scaled_v_.data() + d0,
                          phi_next.value(p), d1 - d0);
  for (std::size_t p = 0; p < phi.size(); ++p)
    row::add_coefficients(w_.data() + static_cast<std::size_t>(phi.index(p)) * S + d0, scaled_w_.data() + d0,
                          phi.value(p), d1 - d0);
}

// ---- the lazy scheme ----

void PredictionBank::lazy_bookkeeping() {
  const std::size_t K = columns();
  const std::uint64_t now = trace_.step();
  const std::uint64_t now_bit = std::uint64_t{1} << ring_slot(now);
  const std::uint64_t* reported = trace_.reported();
  const Real* stored = trace_.stored();
  const bool g = gtd();
  if (g) std::fill(squares_.begin(), squares_.end(), Real(0));
  std::uint64_t live = now_bit;
  for (std::size_t j = 0; j < trace_.size(); ++j) {
    live |= std::uint64_t{1} << ring_slot(reported[j]);
    if (g)
      for (std::size_t k = 0; k < K; ++k) squares_[k] += stored[j * K + k] * stored[j * K + k];
  }
  std::uint64_t used = live;
  const TraceChanges& changes = trace_.changes();
  for (std::size_t r = 0; r < changes.size(); ++r) used |= std::uint64_t{1} << ring_slot(changes.since[r]);
  used &= ~now_bit;  // now's slot starts this step at 0
  live_slots_.clear();
  used_slots_.clear();
  for (std::uint64_t m = live; m != 0; m &= m - 1) live_slots_.push_back(static_cast<std::uint64_t>(std::countr_zero(m)));
  for (std::uint64_t m = used; m != 0; m &= m - 1) used_slots_.push_back(static_cast<std::uint64_t>(std::countr_zero(m)));
}

void PredictionBank::rescale_pending(std::size_t d0, std::size_t d1) {
  // The trace multiplied column k's stored values by f: the pending sums, in units of 1/stored,
  // are divided by f (and A_d = Σ ẽ w multiplied), so that ẽ·P and c·A keep their values.
  const std::size_t S = stride_, K = columns();
  for (std::size_t k = column_[d0]; k < K && first_[k] < d1; ++k) {
    const Real f = trace_.renormalised(k);
    if (f == 1) continue;
    const std::size_t lo = std::max(d0, first_[k]), hi = std::min(d1, first_[k + 1]);
    for (std::uint64_t h : used_slots_) {
      row::divide(pending_v_.data() + h * S + lo, f, hi - lo);
      if (gtd()) row::divide(pending_w_.data() + h * S + lo, f, hi - lo);
    }
    if (gtd())
      for (std::size_t d = lo; d < hi; ++d) corr_[d] *= f;
  }
}

void PredictionBank::sync_reported_rows(std::size_t d0, std::size_t d1) {
  const std::size_t S = stride_, K = columns();
  const bool g = gtd();
  const TraceChanges& ch = trace_.changes();
  const std::size_t k_end = column_[d1 - 1] + 1;
  // A column whose scale restarted at 1 holds only entries added in this step: A_d (kept in
  // units of 1/scale) starts again from 0, so no rounding residue of the old units survives.
  if (g)
    for (std::size_t k = column_[d0]; k < k_end; ++k)
      if (trace_.restarted(k))
        std::fill(corr_.begin() + std::max(d0, first_[k]), corr_.begin() + std::min(d1, first_[k + 1]), Real(0));
  constexpr std::size_t kAhead = 2;  // reports prefetched ahead of the one being synced
  for (std::size_t r = 0; r < ch.size(); ++r) {
    if (r + kAhead < ch.size()) {
      const std::size_t next = static_cast<std::size_t>(ch.index[r + kAhead]) * S + d0;
      row::prefetch(v_.data() + next, d1 - d0);
      if (g) row::prefetch(w_.data() + next, d1 - d0);
    }
    const std::size_t i = ch.index[r];
    const std::size_t h = ring_slot(ch.since[r]);
    const Real* before = &ch.before[r * K];
    const Real* after = &ch.after[r * K];
    Real* vrow = v_.data() + i * S;
    Real* wrow = g ? w_.data() + i * S : nullptr;
    const Real* pv = pending_v_.data() + h * S;
    const Real* pw = g ? pending_w_.data() + h * S : nullptr;
    for (std::size_t k = column_[d0]; k < k_end; ++k) {
      const Real eb = before[k], ea = after[k];
      const std::size_t lo = std::max(d0, first_[k]), hi = std::min(d1, first_[k + 1]), n = hi - lo;
      if (!g) {
        if (eb != 0) row::sync(vrow + lo, eb, pv + lo, n);
        continue;
      }
      const Real change = trace_.restarted(k) ? ea : ea - eb;  // A_d follows ẽ (see above)
      if (eb != 0) {
        row::sync_pair(vrow + lo, wrow + lo, corr_.data() + lo, eb, change, pv + lo, pw + lo, n);
      } else if (change != 0) {
        row::add_scaled_row(corr_.data() + lo, wrow + lo, change, n);
      }
    }
    // The row is exact now: if it is in φ, read it for vᵀφ and wᵀφ while it is in cache.
    const Real x = ch.phi[r];
    if (x != 0) {
      row::add_scaled_row(pred_.data() + d0, vrow + d0, x, d1 - d0);
      if (g) row::add_scaled_row(wphi_.data() + d0, wrow + d0, x, d1 - d0);
    }
  }
}

void PredictionBank::lazy_demons(std::size_t d0, std::size_t d1, const SparseVector& phi,
                                 const SparseVector& phi_next, const ColumnStep* steps, const Real* reward,
                                 const Real* z) {
  const std::size_t S = stride_;
  const std::uint64_t now = trace_.step();
  const bool g = gtd();
  rescale_pending(d0, d1);
  // Nothing is pending yet for rows synced in this step.
  std::fill(pending_v_.begin() + ring_slot(now) * S + d0, pending_v_.begin() + ring_slot(now) * S + d1, Real(0));
  if (g) std::fill(pending_w_.begin() + ring_slot(now) * S + d0, pending_w_.begin() + ring_slot(now) * S + d1, Real(0));
  // vᵀφ and wᵀφ: the reported rows of φ are read while syncing them, the others after.
  std::fill(pred_.begin() + d0, pred_.begin() + d1, Real(0));
  std::fill(pred_next_.begin() + d0, pred_next_.begin() + d1, Real(0));
  if (g) std::fill(wphi_.begin() + d0, wphi_.begin() + d1, Real(0));
  sync_reported_rows(d0, d1);
  const std::uint8_t* covered = trace_.changes().covered.data();
  sum_true_rows(v_, pending_v_, phi, d0, d1, covered, pred_.data());
  sum_true_rows(v_, pending_v_, phi_next, d0, d1, nullptr, pred_next_.data());
  if (g) sum_true_rows(w_, pending_w_, phi, d0, d1, covered, wphi_.data());
  for (std::size_t d = d0; d < d1; ++d) {
    const Real gn = steps[column_[d]].gamma_next;
    delta_[d] = reward[d] + (1 - gn) * z[d] + gn * pred_next_[d] - pred_[d];
  }
  advance(d0, d1, phi, phi_next, steps);
  if (g && now % kRecompute == 0) recompute_correlations(d0, d1);
}

void PredictionBank::advance(std::size_t d0, std::size_t d1, const SparseVector& phi, const SparseVector& phi_next,
                             const ColumnStep* steps) {
  const std::size_t S = stride_, K = columns(), n = d1 - d0;
  const bool g = gtd();
  // scaled_v_, scaled_w_: this step's updates along ẽ; ew_, wphi_ become the GTD corrections'
  // coefficients −α γ'(1−λ')(eᵀw) and −α_w (wᵀφ).
  for (std::size_t d = d0; d < d1; ++d) {
    const std::size_t k = column_[d];
    const Real c = trace_.scale(k);
    scaled_v_[d] = params_.alpha[d] * delta_[d] * c;
    if (!g) continue;
    const ColumnStep& s = steps[k];
    const Real ew = c * corr_[d];  // eᵀw: new e, old w
    scaled_w_[d] = params_.alpha_w[d] * delta_[d] * c;
    corr_[d] += scaled_w_[d] * squares_[k];  // every w_i moves by α_w δ c ẽ_i: A_d by α_w δ c Σ ẽ²
    ew_[d] = -(params_.alpha[d] * s.gamma_next * (1 - s.lambda_next) * ew);
    wphi_[d] = -params_.alpha_w[d] * wphi_[d];
  }
  for (std::uint64_t h : live_slots_) {
    row::add_vector(pending_v_.data() + h * S + d0, scaled_v_.data() + d0, n);
    if (g) row::add_vector(pending_w_.data() + h * S + d0, scaled_w_.data() + d0, n);
  }
  if (!g) return;
  // v += κ φ' (an additive change: no sync needed);  w += μ φ, and A_d follows w.
  for (std::size_t p = 0; p < phi_next.size(); ++p)
    row::add_coefficients(v_.data() + static_cast<std::size_t>(phi_next.index(p)) * S + d0, ew_.data() + d0,
                          phi_next.value(p), n);
  const Real* stored = trace_.stored();
  const std::size_t k_end = column_[d1 - 1] + 1;
  for (std::size_t p = 0; p < phi.size(); ++p) {
    const Index i = phi.index(p);
    Real* wrow = w_.data() + static_cast<std::size_t>(i) * S;
    const Real x = phi.value(p);
    const std::int32_t j = trace_.position(i);
    if (j < 0) {
      row::add_coefficients(wrow + d0, wphi_.data() + d0, x, n);
      continue;
    }
    const Real* e = stored + static_cast<std::size_t>(j) * K;
    for (std::size_t k = column_[d0]; k < k_end; ++k) {
      const std::size_t lo = std::max(d0, first_[k]), hi = std::min(d1, first_[k + 1]);
      row::add_coefficients_tracked(wrow + lo, corr_.data() + lo, wphi_.data() + lo, x, e[k], hi - lo);
    }
  }
}

void PredictionBank::recompute_correlations(std::size_t d0, std::size_t d1) {
  const std::size_t S = stride_, K = columns();
  const std::size_t k_end = column_[d1 - 1] + 1;
  const Index* idx = trace_.indices();
  const Real* stored = trace_.stored();
  const std::uint64_t* reported = trace_.reported();
  std::fill(corr_.begin() + d0, corr_.begin() + d1, Real(0));
  for (std::size_t j = 0; j < trace_.size(); ++j) {
    const Real* wrow = w_.data() + static_cast<std::size_t>(idx[j]) * S;
    const Real* pw = pending_w_.data() + ring_slot(reported[j]) * S;
    for (std::size_t k = column_[d0]; k < k_end; ++k) {
      const Real s = stored[j * K + k];
      if (s == 0) continue;
      const std::size_t lo = std::max(d0, first_[k]), hi = std::min(d1, first_[k + 1]);
      row::add_true_row(corr_.data() + lo, wrow + lo, s, s, pw + lo, hi - lo);  // A += ẽ (ŵ + ẽ P)
    }
  }
}

void PredictionBank::flush() noexcept {
  const std::size_t S = stride_, K = columns();
  const Index* idx = trace_.indices();
  const Real* stored = trace_.stored();
  const std::uint64_t* reported = trace_.reported();
  for (std::size_t j = 0; j < trace_.size(); ++j) {
    const std::size_t i = idx[j], h = ring_slot(reported[j]);
    for (std::size_t k = 0; k < K; ++k) {
      const Real s = stored[j * K + k];
      if (s == 0) continue;
      const std::size_t lo = first_[k], n = first_[k + 1] - lo;
      row::sync(v_.data() + i * S + lo, s, pending_v_.data() + h * S + lo, n);
      if (gtd()) row::sync(w_.data() + i * S + lo, s, pending_w_.data() + h * S + lo, n);
    }
  }
}

std::size_t PredictionBank::resident_bytes() const {
  return shares_weights() ? 0 : v_.resident_bytes() + w_.resident_bytes();
}

// ---- parameter sharing ----

void PredictionBank::share_weights_of(PredictionBank& owner) {
  if (owner.params_.kind != params_.kind || owner.memory_ != memory_ || owner.stride_ != stride_ ||
      owner.first_ != first_ || owner.params_.update != params_.update)
    throw std::invalid_argument("PredictionBank::share_weights_of: the banks differ in kind, memory or columns");
  v_ = ZeroedArray<Real>::view_of(owner.v_);
  w_ = ZeroedArray<Real>::view_of(owner.w_);
}

void PredictionBank::begin_turn() {
  if (lazy() && gtd() && demons_ > 0) recompute_correlations(0, demons_);
}

void PredictionBank::end_turn() {
  if (!lazy()) return;  // eager: nothing is ever pending
  flush();
  // Every row is exact now: no update is pending since any step (P_d(h) = 0 for every h).
  std::fill(pending_v_.begin(), pending_v_.end(), Real(0));
  std::fill(pending_w_.begin(), pending_w_.end(), Real(0));
}

}  // namespace horde
