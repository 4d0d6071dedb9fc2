#include "core/banks/prediction_bank.h"

#include <algorithm>
#include <numeric>
#include <string>

#include "core/check.h"

namespace horde {
namespace {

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
      v_(params.memory * total(params.column_sizes)),
      w_(params.kind == PredictionKind::gtd ? params.memory * total(params.column_sizes) : 0),
      trace_(params.memory, params.column_sizes.size(), params.trace) {
  const std::size_t K = params.column_sizes.size();
  first_.assign(K + 1, 0);
  for (std::size_t k = 0; k < K; ++k) first_[k + 1] = first_[k] + params.column_sizes[k];
  column_.resize(demons_);
  for (std::size_t k = 0; k < K; ++k) std::fill(column_.begin() + first_[k], column_.begin() + first_[k + 1], k);
  for (auto* buffer : {&pred_, &pred_next_, &delta_, &ew_, &wphi_, &scaled_v_, &scaled_w_}) buffer->assign(demons_, 0);
  decay_.assign(K, 0);
  add_.assign(K, 0);
  follow_on_.assign(K, 0);
  rho_prev_.assign(K, 0);
}

void PredictionBank::start_episode() noexcept {
  trace_.clear();
  std::fill(follow_on_.begin(), follow_on_.end(), Real(0));
  std::fill(rho_prev_.begin(), rho_prev_.end(), Real(0));
}

Real PredictionBank::correction_weight(std::size_t i, std::size_t d) const noexcept {
  return params_.kind == PredictionKind::gtd ? w_[i * demons_ + d] : Real(0);
}

void PredictionBank::sum_rows(const ZeroedArray<Real>& m, const SparseVector& phi, std::size_t d0, std::size_t d1,
                              Real* out) const noexcept {
  std::fill(out + d0, out + d1, Real(0));
  for (std::size_t p = 0; p < phi.size(); ++p) {
    const Real* row = m.data() + static_cast<std::size_t>(phi.index(p)) * demons_;
    const Real x = phi.value(p);
    for (std::size_t d = d0; d < d1; ++d) out[d] += x * row[d];
  }
}

void PredictionBank::predict(const SparseVector& phi, Real* out) const noexcept {
  std::fill(out, out + demons_, Real(0));
  for (std::size_t p = 0; p < phi.size(); ++p) {
    const Real* row = v_.data() + static_cast<std::size_t>(phi.index(p)) * demons_;
    const Real x = phi.value(p);
    for (std::size_t d = 0; d < demons_; ++d) out[d] += x * row[d];
  }
}

Real PredictionBank::predict(const SparseVector& phi, std::size_t d) const noexcept {
  Real sum = 0;
  for (std::size_t p = 0; p < phi.size(); ++p) sum += phi.value(p) * v_[static_cast<std::size_t>(phi.index(p)) * demons_ + d];
  return sum;
}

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
}

void PredictionBank::update_demons(std::size_t d0, std::size_t d1, const SparseVector& phi,
                                   const SparseVector& phi_next, const ColumnStep* steps, const Real* reward,
                                   const Real* z) {
  const std::size_t D = demons_, K = columns();
  const bool gtd = params_.kind == PredictionKind::gtd;
  sum_rows(v_, phi, d0, d1, pred_.data());
  sum_rows(v_, phi_next, d0, d1, pred_next_.data());
  if (gtd) sum_rows(w_, phi, d0, d1, wphi_.data());
  for (std::size_t d = d0; d < d1; ++d) {
    const Real g = steps[column_[d]].gamma_next;
    delta_[d] = reward[d] + (1 - g) * z[d] + g * pred_next_[d] - pred_[d];
    scaled_v_[d] = params_.alpha[d] * delta_[d];
    if (gtd) scaled_w_[d] = params_.alpha_w[d] * delta_[d];
  }
  if (gtd) std::fill(ew_.begin() + d0, ew_.begin() + d1, Real(0));

  // One fused pass over the trace: eᵀw from the old w, then v += αδe and w += α_wδe.
  const Index* idx = trace_.indices();
  const Real* val = trace_.values();
  for (std::size_t j = 0; j < trace_.size(); ++j) {
    Real* vrow = v_.data() + static_cast<std::size_t>(idx[j]) * D;
    Real* wrow = gtd ? w_.data() + static_cast<std::size_t>(idx[j]) * D : nullptr;
    for (std::size_t k = 0; k < K; ++k) {
      const std::size_t lo = std::max(d0, first_[k]), hi = std::min(d1, first_[k + 1]);
      if (lo >= hi) continue;
      const Real e = val[j * K + k];
      if (e == Real(0)) continue;
      if (gtd) {
        for (std::size_t d = lo; d < hi; ++d) {
          ew_[d] += e * wrow[d];
          wrow[d] += scaled_w_[d] * e;
          vrow[d] += scaled_v_[d] * e;
        }
      } else {
        for (std::size_t d = lo; d < hi; ++d) vrow[d] += scaled_v_[d] * e;
      }
    }
  }
  if (!gtd) return;

  // Gradient corrections: v -= α_v γ'(1-λ')(eᵀw) φ',  w -= α_w (wᵀφ) φ.
  for (std::size_t d = d0; d < d1; ++d) {
    const ColumnStep& s = steps[column_[d]];
    ew_[d] *= params_.alpha[d] * s.gamma_next * (1 - s.lambda_next);
    wphi_[d] *= params_.alpha_w[d];
  }
  for (std::size_t p = 0; p < phi_next.size(); ++p) {
    Real* vrow = v_.data() + static_cast<std::size_t>(phi_next.index(p)) * D;
    const Real x = phi_next.value(p);
    for (std::size_t d = d0; d < d1; ++d) vrow[d] -= ew_[d] * x;
  }
  for (std::size_t p = 0; p < phi.size(); ++p) {
    Real* wrow = w_.data() + static_cast<std::size_t>(phi.index(p)) * D;
    const Real x = phi.value(p);
    for (std::size_t d = d0; d < d1; ++d) wrow[d] -= wphi_[d] * x;
  }
}

std::size_t PredictionBank::resident_bytes() const { return v_.resident_bytes() + w_.resident_bytes(); }

}  // namespace horde
