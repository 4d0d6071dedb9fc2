// perturbed_gibbs: the paper's Off-PAC behaviour π_b, the actor's Gibbs policy with one
// action's preference raised by β with probability p.
#include "answers/answer_functions.h"

namespace horde {

TypeEntry<PolicyBuilder> perturbed_gibbs_policy() {
  return {"perturbed_gibbs",
          "the paper's Off-PAC behaviour: Gibbs, with probability p one uniformly chosen action's preference raised by β",
          {demon_param(), bounded(number_param("probability", "chance p of a perturbation", 0.01), 0, 1),
           number_param("beta", "size β of the perturbation", 0.5), temperature_param()},
          policy_builder(PolicyKind::perturbed_gibbs)};
}

}  // namespace horde
