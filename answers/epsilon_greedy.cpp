// epsilon_greedy: greedy with probability 1 − ε, else uniform: an exploring behaviour π_b.
#include "answers/answer_functions.h"

namespace horde {

TypeEntry<PolicyBuilder> epsilon_greedy_policy() {
  return {"epsilon_greedy", "greedy with probability 1-ε, else uniform",
          {demon_param(), bounded(number_param("epsilon", "exploration probability ε", 0.05), 0, 1)},
          policy_builder(PolicyKind::epsilon_greedy)};
}

}  // namespace horde
