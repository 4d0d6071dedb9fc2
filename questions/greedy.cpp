// greedy: argmax of a demon's action values, the target π of Greedy-GQ's control question.
#include "questions/question_functions.h"

namespace horde {

TypeEntry<PolicyBuilder> greedy_policy() {
  return {"greedy", "argmax of a demon's action values (ties to the lowest action)", {demon_param()},
          policy_builder(PolicyKind::greedy)};
}

}  // namespace horde
