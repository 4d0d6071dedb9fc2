// The per-step scalars a demon sees for one transition S_t -A_t-> S_{t+1}: its question's
// γ, r, z (at both ends of the step), its answer's λ and I, and the importance ratio ρ.
// Feature vectors travel separately (they are shared by many demons); these scalars are
// per demon. Defaults describe an on-policy, continuing, undiscounted TD(0) step with no
// cumulant, so a caller only sets what its question uses.
#pragma once

#include <string_view>

#include "core/real.h"

namespace horde {

struct Transition {
  Real rho = 1;          // ρ_t = π(A_t|S_t)/π_b(A_t|S_t) >= 0; ignored by TD(λ) (on-policy), Greedy-GQ and Off-PAC (they compute it)
  Real interest = 1;     // I(S_t) in [0, 1]: how much the demon cares about this step
  Real gamma = 1;        // γ(S_t) in [0, 1]: decays the previous trace (and, in ETD, the follow-on trace)
  Real lambda = 0;       // λ(S_t) in [0, 1]: trace decay at S_t
  Real reward = 0;       // r(S_{t+1}): transient cumulant
  Real z = 0;            // z(S_{t+1}): terminal cumulant, paid with weight 1 − γ(S_{t+1})
  Real gamma_next = 1;   // γ(S_{t+1}) in [0, 1]; 0 at a true termination (the bootstrap term vanishes)
  Real lambda_next = 0;  // λ(S_{t+1}) in [0, 1]: weights the gradient-correction terms of GTD/GQ
};

// Throws InvalidParameter ("<where>: gamma = 1.5: expected a value in [0, 1]") unless
// γ, λ, I, γ', λ' are in [0, 1], ρ >= 0 and finite, and r, z are finite. Learners call it on
// every update: a handful of compares, with the message built only on failure.
void check_transition(std::string_view where, const Transition& t);

// True when every field of t is in its domain (the fast path of check_transition).
inline bool transition_is_valid(const Transition& t) noexcept {
  auto unit = [](Real x) { return x >= 0 && x <= 1; };  // false for NaN
  auto finite = [](Real x) { return x - x == 0; };      // false for NaN and ±inf
  return unit(t.gamma) && unit(t.lambda) && unit(t.interest) && unit(t.gamma_next) && unit(t.lambda_next) &&
         t.rho >= 0 && finite(t.rho) && finite(t.reward) && finite(t.z);
}

}  // namespace horde
