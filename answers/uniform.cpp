// uniform: every action with probability 1/A. An answer's room: the exploring behaviour π_b
// (a random behaviour); a target may name it too.
#include "answers/answer_functions.h"

namespace horde {

TypeEntry<PolicyBuilder> uniform_policy() {
  return {"uniform", "every action with probability 1/A", {}, policy_builder(PolicyKind::uniform)};
}

}  // namespace horde
