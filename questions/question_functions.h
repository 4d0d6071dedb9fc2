// The question functions a demon's question {target π, γ, r, z} may name by `type:`.
// Targets are policies (core/horde policy_types()); γ, r and z are scalar functions of the
// state: the common ones every slot accepts (scaled, sum, product, indicator, clip,
// terminate_when for pseudo-termination, timescale for nexting's γ = 1 − 1/steps).
#pragma once

#include "core/horde/builders.h"

namespace horde {

const SignalFunctionTable& question_functions();  // for γ, r and z

}  // namespace horde
