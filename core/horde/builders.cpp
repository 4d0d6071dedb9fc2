#include "core/horde/builders.h"

namespace horde {

std::vector<Index> lookup_all(const std::vector<std::string>& names, const SignalLookup& lookup) {
  std::vector<Index> out;
  for (const auto& n : names) out.push_back(lookup(n));
  return out;
}

PolicyBuilder policy_builder(PolicyKind kind) {
  return [kind](const Params& p) {
    PolicyDecl d;
    d.kind = kind;
    if (p.has("distribution")) d.distribution = p.numbers("distribution");
    if (p.has("action")) d.action = static_cast<std::size_t>(p.integer("action"));
    if (p.has("demon")) d.demon = p.text("demon");
    d.epsilon = p.number_or("epsilon", d.epsilon);
    d.temperature = p.number_or("temperature", d.temperature);
    d.probability = p.number_or("probability", d.probability);
    d.beta = p.number_or("beta", d.beta);
    return d;
  };
}

ParamSpec demon_param() {
  return typed_param("demon", ParamSpec::Type::text, "the gq, greedy_gq or off_pac demon whose values it follows", true);
}

ParamSpec temperature_param() {
  return bounded(number_param("temperature", "divides the preferences before the softmax", 1.0), 0, std::nullopt, true);
}

}  // namespace horde
