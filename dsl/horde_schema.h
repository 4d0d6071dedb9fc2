// The schema of a Horde config (after composition and template expansion):
//   environment: {type: NAME, ...}                          required
//   signals:     {NAME: function slot}                      derived signals
//   features:    {NAME: {type: tile_coder | ..., ...}}      feature maps φ
//   policies:    {NAME: {type: ..., ...} | Lua function}    policies π, π_b
//   demons:      [ {name, learner, question, answer}, ... ] unique names
//   run:         {steps, episodes, seed, threads, log: {interval, metrics}, record: {folder, trajectory},
//                checkpoint_every}
// A demon: learner {type, step sizes and trace parameters of that type},
// question {target π, gamma γ, r, z}, answer {behaviour π_b, interest I, features φ, lambda λ}.
// Defaults make the resolved config complete; see docs in horde_schema.cpp for each key.
#pragma once

#include "dsl/diagnostics.h"
#include "dsl/function_slot.h"
#include "dsl/registries.h"
#include "dsl/schema.h"
#include "dsl/spec.h"

namespace horde {

// The whole-config schema; `services` must outlive every validation with it.
Schema horde_config_schema(const Registries& registries, const SlotServices* services);

// The names a config declares, as validation scopes: "signal" (declared signals plus the
// environment's, closed only when the environment's are known), "policy", "feature".
void declare_names(const Spec& root, const Registries& registries, ValidationContext& context);

// Validates a composed, template-expanded config in place: reports every error, fills
// defaults, compiles Lua function slots, orders keys canonically.
void validate_horde_config(Spec& root, const Registries& registries, const SlotServices& services,
                           Diagnostics& diagnostics);

}  // namespace horde
