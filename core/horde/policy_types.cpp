// The policy types of `policies: {name: {type: ...}}`, used for targets π and behaviours π_b.
#include "core/horde/builders.h"

namespace horde {
namespace {

ParamSpec demon_param() {
  ParamSpec p = typed_param("demon", ParamSpec::Type::text, "the gq, greedy_gq or off_pac demon whose values it follows", true);
  return p;
}

PolicyBuilder make(PolicyKind kind) {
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

PolicyTable make_table() {
  PolicyTable t("policy");
  const ParamSpec temperature =
      bounded(number_param("temperature", "divides the preferences before the softmax", 1.0), 0, std::nullopt, true);
  t.add({"uniform", "every action with probability 1/A", {}, make(PolicyKind::uniform)});
  ParamSpec distribution = typed_param("distribution", ParamSpec::Type::numbers, "one probability per action, summing to 1", true);
  t.add({"fixed", "a fixed distribution over the actions", {distribution}, make(PolicyKind::fixed)});
  t.add({"constant_action", "always the same action",
         {bounded(required(integer_param("action", "the action")), 0, std::nullopt)}, make(PolicyKind::constant_action)});
  t.add({"greedy", "argmax of a demon's action values (ties to the lowest action)", {demon_param()},
         make(PolicyKind::greedy)});
  t.add({"epsilon_greedy", "greedy with probability 1-ε, else uniform",
         {demon_param(), bounded(number_param("epsilon", "exploration probability ε", 0.05), 0, 1)},
         make(PolicyKind::epsilon_greedy)});
  t.add({"gibbs", "softmax of a demon's preferences (an Off-PAC actor, or action values)",
         {demon_param(), temperature}, make(PolicyKind::gibbs)});
  t.add({"perturbed_gibbs",
         "the paper's Off-PAC behaviour: Gibbs, with probability p one uniformly chosen action's preference raised by β",
         {demon_param(), bounded(number_param("probability", "chance p of a perturbation", 0.01), 0, 1),
          number_param("beta", "size β of the perturbation", 0.5), temperature},
         make(PolicyKind::perturbed_gibbs)});
  return t;
}

}  // namespace

const PolicyTable& policy_types() {
  static const PolicyTable table = make_table();
  return table;
}

}  // namespace horde
