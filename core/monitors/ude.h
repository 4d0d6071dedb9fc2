// UDE, the unexpected-demon-error monitor: |mean δ| / (sqrt(var δ) + 0.001), with mean and
// variance as exponential averages of rate β. To be unbiased from the first step, the rate
// is normalised as in RUPEE: τ = (1−β)τ + β (τ₀ = 0), β_t = β/τ (so β_1 = 1), then
//   m' = m + β_t(δ − m),   var' = (1 − β_t)(var + β_t(δ − m)²)   (West's exponential variance).
#pragma once

#include "core/real.h"

namespace horde {

class StateReader;  // core/horde/state_archive.h
class StateWriter;

class Ude {
 public:
  explicit Ude(Real beta);  // InvalidParameter unless β in (0, 1]

  Real update(Real delta);   // one δ; returns UDE
  void reset() noexcept;     // forget all steps

  Real value() const noexcept { return value_; }                       // UDE after the last update
  Real mean() const noexcept { return static_cast<Real>(mean_); }      // exponential mean of δ
  Real variance() const noexcept { return static_cast<Real>(var_); }   // exponential variance of δ
  Real beta() const noexcept { return beta_; }                         // β
  void save(StateWriter& out) const;  // the running averages (checkpoints)
  void load(StateReader& in);         // restores what save() wrote

 private:
  template <class Self, class Archive>
  static void fields(Self& self, Archive& archive);  // the members save() and load() move

  Real beta_;
  double tau_ = 0;
  double mean_ = 0;
  double var_ = 0;
  Real value_ = 0;
};

}  // namespace horde
