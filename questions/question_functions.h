// The question functions: what a demon's question {target π, γ, r, z} may name by `type:`.
// One concept per file, each registering its `type:` name here:
//   scalar functions of the state for γ, r and z — scaled, sum, product, indicator, clip (the
//   cumulant's arithmetic), terminate_when (pseudo-termination), timescale (nexting's γ);
//   target policies π — constant_action, greedy (Greedy-GQ's target), gibbs (Off-PAC's actor).
// The answer slots I and λ accept the same scalar functions, and the policy table joins these
// targets with answers/' behaviours: dsl/standard_registries.cpp builds both joined tables.
#pragma once

#include "core/horde/builders.h"

namespace horde {

const SignalFunctionTable& question_functions();  // for γ, r and z, in registration order

// The registrations, one per file (questions/NAME.cpp).
TypeEntry<SignalFunctionBuilder> scaled_function();
TypeEntry<SignalFunctionBuilder> sum_function();
TypeEntry<SignalFunctionBuilder> product_function();
TypeEntry<SignalFunctionBuilder> indicator_function();
TypeEntry<SignalFunctionBuilder> clip_function();
TypeEntry<SignalFunctionBuilder> terminate_when_function();
TypeEntry<SignalFunctionBuilder> timescale_function();
TypeEntry<PolicyBuilder> constant_action_policy();
TypeEntry<PolicyBuilder> greedy_policy();
TypeEntry<PolicyBuilder> gibbs_policy();

}  // namespace horde
