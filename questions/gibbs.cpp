// gibbs: softmax of a demon's preferences, the target π an Off-PAC actor learns (the
// role-assignment policy); its perturbed form is the behaviour (answers/perturbed_gibbs.cpp).
#include "questions/question_functions.h"

namespace horde {

TypeEntry<PolicyBuilder> gibbs_policy() {
  return {"gibbs", "softmax of a demon's preferences (an Off-PAC actor, or action values)",
          {demon_param(), temperature_param()}, policy_builder(PolicyKind::gibbs)};
}

}  // namespace horde
