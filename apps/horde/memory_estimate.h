// What a compiled Horde will allocate, as an upper bound that `check` prints and that both
// `check` and `run` hold against this machine's memory before anything is allocated: each
// solo learner's weights (θ, w) and its lazy trace (a memory-sized slot table plus room for
// cap + 8192 entries, core/learners/lazy_trace.cpp), each bank's weight arrays and trace.
#pragma once

#include <cstddef>

#include "core/horde/model.h"
#include "dsl/diagnostics.h"
#include "dsl/spec.h"

namespace horde {

// Bytes of a lazy trace over `weights` entries that keeps at most `cap` of them.
double lazy_trace_bytes(double weights, std::size_t cap);

// Bytes of one traced weight vector (θ, w and their lazy trace) of `weights` entries.
double traced_weight_bytes(double weights, std::size_t cap);

// Bytes of bank `b`'s weights and trace.
double bank_bytes(const HordeModel& model, std::size_t b);

// Bytes of solo demon `id`'s learner.
double solo_bytes(const HordeModel& model, Index id);

// The sum over banks and solo demons, for one Horde.
double horde_bytes(const HordeModel& model);

// This machine's physical memory in bytes (0 when unknown).
double machine_bytes();

// Reports an error, located at the `memory` (or `size`) key of the feature map that holds the
// most, when `hordes` Hordes of `model` would need more than the machine has, or when one
// learner's weights exceed what its trace can index (2^30 - 1 entries). True when it fits.
bool require_memory_fits(const HordeModel& model, int hordes, const Spec& config, Diagnostics& diagnostics);

}  // namespace horde
