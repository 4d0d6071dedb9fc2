// RUPEE (White 2015, §8.4.2), a learning-progress monitor of one demon, exactly ALGORITHMS.md:
//   h += α_h(δe − (hᵀφ)φ),  τ = (1−β₀)τ + β₀,  β = β₀/τ,  d̄ = (1−β)d̄ + βδe,
//   RUPEE = sqrt(|hᵀd̄|),   defaults α_h = 5α, β₀ = α/30 (α: the demon's step size).
// d̄ is dense, but a step costs O(|φ| + |e|): d̄ is stored as κ·D (the (1−β) decay scales κ)
// and hᵀd̄ = κ·P with P = Σ_i h_i D_i kept up to date on the entries a step changes. P is
// recomputed exactly (one dense pass) every `refresh_every` steps and when κ is renormalised.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/learners/lazy_trace.h"
#include "core/real.h"
#include "core/sparse_vector.h"

namespace horde {

class StateReader;  // core/horde/state_archive.h
class StateWriter;

struct RupeeParams {
  Index memory = 0;                        // size of the demon's weight vector (>= 1)
  Real alpha = 0;                          // the demon's step size α (> 0): sets the defaults
  std::optional<Real> alpha_h;             // step size of h (> 0); unset: 5α
  std::optional<Real> beta0;               // β₀ in (0, 1]; unset: α/30
  std::uint64_t refresh_every = 100000;    // steps between exact recomputations of hᵀd̄ (>= 1)
};

class Rupee {
 public:
  explicit Rupee(const RupeeParams& params);  // InvalidParameter on a bad parameter

  // One step with the demon's δ, its features φ_t (in weight space: φ(S,A) for action values)
  // and its trace e_t after the update; returns RUPEE. InvalidParameter if e's memory differs.
  Real update(Real delta, const SparseVector& phi, const LazyTrace& e);
  // The same step for a trace given as a visitor: for_each_entry(f) calls f(i, e_i) for every
  // stored entry, indices below memory() (a bank's shared trace column, for instance).
  template <class ForEachEntry>
  Real update_entries(Real delta, const SparseVector& phi, ForEachEntry&& for_each_entry);
  Index memory() const noexcept { return memory_; }       // size of h and d̄
  void reset() noexcept;                                // h = d̄ = 0, τ = 0 (a new run)

  Real value() const noexcept { return value_; }          // RUPEE after the last update
  Real alpha_h() const noexcept { return alpha_h_; }      // α_h in use
  Real beta0() const noexcept { return beta0_; }          // β₀ in use
  Real h_at(Index i) const noexcept { return hd_[i].h; }  // h_i (for tests)
  Real dbar_at(Index i) const noexcept { return kappa_ * hd_[i].d; }  // d̄_i (for tests)
  void save(StateWriter& out) const;  // h, d̄ and the running scalars (checkpoints)
  void load(StateReader& in);         // restores what save() wrote

 private:
  void refresh() noexcept;  // D *= κ, κ = 1, P = Σ h_i D_i exactly
  template <class Self, class Archive>
  static void scalars(Self& self, Archive& archive);  // the running scalars save() and load() move after h and D
  double begin_step();  // τ, β, κ of this step; returns β/κ (D_i += that·δ·e_i)
  Real end_step(const SparseVector& phi, double h_phi, double p);  // h's φ correction, P, RUPEE

  Index memory_;
  Real alpha_h_;
  Real beta0_;
  std::uint64_t refresh_every_;
  // h_i and D_i side by side (d̄ = κ·D): a step reads and writes both at each trace entry, so
  // one cache line serves both (with two vectors a large trace touched twice the lines).
  struct Pair {
    Real h = 0, d = 0;
  };
  std::vector<Pair> hd_;
  double kappa_ = 1;      // common scale of d̄
  double product_ = 0;    // P = Σ h_i D_i
  double tau_ = 0;        // τ
  Real value_ = 0;        // RUPEE
  std::uint64_t steps_ = 0;
};

template <class ForEachEntry>
Real Rupee::update_entries(Real delta, const SparseVector& phi, ForEachEntry&& for_each_entry) {
  Real h_phi_sum = 0;  // hᵀφ before this step, summed as SparseVector::dot sums
  for (std::size_t k = 0; k < phi.size(); ++k) h_phi_sum += hd_[phi.index(k)].h * phi.value(k);
  const double h_phi = h_phi_sum;
  const double d_step = begin_step() * delta;  // D_i += d_step·e_i
  const double h_step = alpha_h_ * delta;                // h_i += h_step·e_i
  // P = Σ h_i D_i follows every change: (h + Δh)(D + ΔD) − hD = hΔD + Δh(D + ΔD).
  double p = product_;
  for_each_entry([&](Index i, Real ei) {
    Pair& x = hd_[i];
    const Real dd = static_cast<Real>(d_step * ei);
    x.d += dd;
    p += static_cast<double>(x.h) * dd;
    const Real dh = static_cast<Real>(h_step * ei);
    x.h += dh;
    p += static_cast<double>(dh) * x.d;
  });
  return end_step(phi, h_phi, p);
}

}  // namespace horde
