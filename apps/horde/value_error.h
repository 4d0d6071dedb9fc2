// The error of a state-value demon to its closed-form answer, on an environment with known
// dynamics (core/environments/known_dynamics.h): the root mean square over the environment's
// states of v̂(s) − v(s), where v̂(s) = θᵀφ(s) is what the demon predicts and v solves
//   v(s) = Σ_a π(a) Σ_outcomes p · (r + (the episode ends ? z : γ v(s')))
// for the demon's target policy π, the environment's reward as cumulant, and constant γ and z.
// This is the λ-independent fixed point of tabular features, and the true value otherwise.
#pragma once

#include <optional>

#include "core/environments/known_dynamics.h"
#include "core/horde/horde.h"

namespace horde {

// None when the question is not one the closed form covers: a control or action-value learner
// (greedy_gq, off_pac, gq), a target policy that is not fixed, uniform or a constant action, a
// cumulant other than the environment's reward, or a γ or z that is not constant.
std::optional<double> value_error(const Horde& horde, Index demon, const KnownDynamics& dynamics);

}  // namespace horde
