// The registries a config is checked against, one per kind of slot. A null registry means
// "not checked": any `type:` with any parameters is accepted, so the spec layer works on its
// own. standard_registries() (standard_registries.h) plugs in core/, questions/ and answers/.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dsl/spec.h"
#include "dsl/type_registry.h"

namespace horde {

struct Registries {
  const TypeRegistry* environments = nullptr;            // environment: {type: ...}
  const TypeRegistry* features = nullptr;                // φ: features.NAME, answer.features
  const TypeRegistry* policies = nullptr;                // π and π_b: policies.NAME, inline policies
  const TypeRegistry* learners = nullptr;                // demon learner: {type: ...}
  const TypeRegistry* signals = nullptr;                 // built-in signal functions (signals.NAME)
  const TypeRegistry* continuations = nullptr;           // γ: question.gamma {type: ...}
  const TypeRegistry* cumulants = nullptr;               // r and z: question.r / question.z {type: ...}
  const TypeRegistry* interests = nullptr;               // I: answer.interest {type: ...}
  const TypeRegistry* trace_decays = nullptr;            // λ: answer.lambda {type: ...}
  // The signal names the configured environment provides (given the `environment:` spec),
  // or nullopt when unknown; when unknown, signal names are not checked.
  std::function<std::optional<std::vector<std::string>>(const Spec& environment)> environment_signals;
};

}  // namespace horde
