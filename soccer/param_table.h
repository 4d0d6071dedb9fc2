// The table of every simulator parameter: its YAML path, type and allowed range. The YAML
// loader, the key=value overrides and the canonical dump all read this one table, so a new
// parameter is added in exactly one place (param_table.cpp).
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

// The entry for a dotted path, or nullptr.
const ParamEntry* find_param(const std::vector<ParamEntry>& table, const std::string& path);

// The closest known path to a misspelt one (edit distance <= 3), or "" if none is close.
std::string closest_param(const std::vector<ParamEntry>& table, const std::string& path);

// Checks the relations between parameters that single ranges cannot express; throws ConfigError.
void validate_relations(const SimParams& p);

}  // namespace horde::soccer
