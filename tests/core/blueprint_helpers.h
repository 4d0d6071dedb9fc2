// Shorthands for writing HordeBlueprints in tests.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/horde/blueprint.h"

namespace horde::testing {

// A policy declaration of `kind` (fixed policies with their distribution).
inline PolicyDecl policy(std::string name, PolicyKind kind, std::vector<double> distribution = {}) {
  PolicyDecl p;
  p.name = std::move(name);
  p.kind = kind;
  p.distribution = std::move(distribution);
  return p;
}

}  // namespace horde::testing
