// The table of every simulator parameter: its YAML path, type and allowed range. The
// soccer_roles environment's parameter specification (the DSL's schema, defaults and ranges)
// and the canonical dump both read this one table, so a new parameter is added in exactly one
// place (param_table.cpp).
#pragma once

#include <string>
#include <vector>

#include "soccer/params.h"

namespace horde::soccer {

// One parameter: where it lives in SimParams and what values it accepts.
struct ParamEntry {
  // The value types a parameter can have.
  enum class Kind { kDouble, kInt, kBool, kPerceptionMode };
  std::string path;   // dotted YAML path, e.g. "ball.roll_tau"
  Kind kind;          // value type
  void* target;       // the field inside the SimParams the table was built for
  double lo = 0;      // inclusive range for numbers
  double hi = 0;
};

// Every parameter of p, in the order of configs/soccer/sim.yaml; entries point into p.
std::vector<ParamEntry> param_table(SimParams& p);

// Checks the relations between parameters that single ranges cannot express; throws
// std::invalid_argument naming both parameters.
void validate_relations(const SimParams& p);

}  // namespace horde::soccer
