// fixed: a fixed distribution over the actions. An answer's room: the behaviour π_b of the
// off-policy counterexamples (Baird's 6/7 dashed, 1/7 solid); a target may name it too.
#include "answers/answer_functions.h"

namespace horde {

TypeEntry<PolicyBuilder> fixed_policy() {
  return {"fixed", "a fixed distribution over the actions",
          {typed_param("distribution", ParamSpec::Type::numbers, "one probability per action, summing to 1", true)},
          policy_builder(PolicyKind::fixed)};
}

}  // namespace horde
