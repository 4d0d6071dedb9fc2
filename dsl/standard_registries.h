// The registries of the built-in types: environments, feature maps, policies and learners
// from core/ (and whatever registered itself, e.g. soccer), question functions (γ, r, z)
// from questions/, answer functions (I, λ) and feature maps from answers/. Environment
// signal names are not filled in here: knowing them needs the environment built from its
// parameters, which is the compiler's job.
#pragma once

#include "dsl/registries.h"

namespace horde {

// Registries over the built-in type tables (built on first use; environments registered
// after that first use are not seen).
const Registries& standard_registries();

}  // namespace horde
