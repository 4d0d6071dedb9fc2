// The registries of the built-in types: environments and learners from core/ (and whatever
// registered itself, e.g. soccer), question functions (γ, r, z) and target policies from
// questions/, feature maps and behaviours from answers/, and the two tables that join the
// rooms. Environment signal names are not filled in here: knowing them needs the environment
// built from its parameters, which is the compiler's job.
#pragma once

#include "core/horde/builders.h"
#include "dsl/registries.h"

namespace horde {

// The scalar functions I and λ accept: the question functions of questions/, as "answer
// function" types (an answer's I and λ are functions of the state as γ is).
const SignalFunctionTable& answer_functions();
// The policy types of `policies:`, targets π (questions/) and behaviours π_b (answers/) in one
// table, since either slot may name any policy: uniform, fixed, constant_action, greedy,
// epsilon_greedy, gibbs, perturbed_gibbs.
const PolicyTable& policy_types();

// Registries over the built-in type tables (built on first use; environments registered
// after that first use are not seen).
const Registries& standard_registries();

}  // namespace horde
