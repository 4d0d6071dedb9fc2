// constant_action: the target policy "if I kept taking action a" (Baird's solid action; the
// Horde paper's "if I keep going forward"): a question's π. A behaviour may name it too.
#include "questions/question_functions.h"

namespace horde {

TypeEntry<PolicyBuilder> constant_action_policy() {
  return {"constant_action", "always the same action",
          {bounded(required(integer_param("action", "the action")), 0, std::nullopt)},
          policy_builder(PolicyKind::constant_action)};
}

}  // namespace horde
