#include "soccer/sim_config.h"

#include <sstream>

#include "soccer/param_table.h"

namespace horde::soccer {

const char* perception_mode_name(PerceptionMode mode) {
  switch (mode) {
    case PerceptionMode::kRealistic: return "realistic";
    case PerceptionMode::kNoiselessCone: return "noiseless-cone";
    case PerceptionMode::kFullState: return "full-state";
  }
  return "?";
}

std::string sim_params_yaml(const SimParams& p) {
  SimParams copy = p;
  std::ostringstream out;
  out.precision(17);
  std::string section;
  for (const auto& e : param_table(copy)) {
    const auto dot = e.path.find('.');
    const std::string s = e.path.substr(0, dot);
    if (s != section) {
      section = s;
      out << s << ":\n";
    }
    out << "  " << e.path.substr(dot + 1) << ": ";
    switch (e.kind) {
      case ParamEntry::Kind::kDouble: out << *static_cast<const double*>(e.target); break;
      case ParamEntry::Kind::kInt: out << *static_cast<const int*>(e.target); break;
      case ParamEntry::Kind::kBool: out << (*static_cast<const bool*>(e.target) ? "true" : "false"); break;
      case ParamEntry::Kind::kPerceptionMode:
        out << perception_mode_name(*static_cast<const PerceptionMode*>(e.target));
        break;
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace horde::soccer
