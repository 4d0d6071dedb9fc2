#include "dsl/standard_registries.h"

#include "answers/answer_functions.h"
#include "core/horde/builders.h"
#include "dsl/param_registry.h"
#include "questions/question_functions.h"

namespace horde {

const SignalFunctionTable& answer_functions() {
  static const SignalFunctionTable table = [] {
    SignalFunctionTable t("answer function");
    for (const auto& entry : question_functions().entries()) t.add(entry);
    return t;
  }();
  return table;
}

const PolicyTable& policy_types() {
  static const PolicyTable table = [] {
    PolicyTable t("policy");
    for (auto entry : {uniform_policy, fixed_policy, constant_action_policy, greedy_policy, epsilon_greedy_policy,
                       gibbs_policy, perturbed_gibbs_policy})
      t.add(entry());
    return t;
  }();
  return table;
}

const Registries& standard_registries() {
  static const TableRegistry<EnvironmentBuilder> environments(environment_types());
  static const TableRegistry<FeatureMapBuilder> features(feature_map_types());
  static const TableRegistry<PolicyBuilder> policies(policy_types());
  static const TableRegistry<LearnerBuilder> learners(learner_types());
  static const TableRegistry<SignalFunctionBuilder> questions(question_functions());
  static const TableRegistry<SignalFunctionBuilder> answers(answer_functions());
  static const Registries registries = [] {
    Registries r;
    r.environments = &environments;
    r.features = &features;
    r.policies = &policies;
    r.learners = &learners;
    r.signals = &questions;
    r.continuations = &questions;
    r.cumulants = &questions;
    r.interests = &answers;
    r.trace_decays = &answers;
    return r;
  }();
  return registries;
}

}  // namespace horde
