// The builder signatures of every type table: what a registered `type:` turns into.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/environments/environment.h"
#include "core/horde/blueprint.h"
#include "core/horde/feature_map.h"
#include "core/horde/params.h"
#include "core/horde/signal_function.h"
#include "core/horde/type_table.h"

namespace horde {

// Resolves a signal name to its slot; throws std::invalid_argument for an unknown name.
using SignalLookup = std::function<Index(const std::string& name)>;

// Scalar functions of the state (cumulants r, z; γ; interests I; λ).
using SignalFunctionBuilder =
    std::function<std::shared_ptr<const SignalFunction>(const Params&, const SignalLookup&)>;
using SignalFunctionTable = TypeTable<SignalFunctionBuilder>;

// Feature maps φ; `signal_count` is the length of the signal vector they will read.
using FeatureMapBuilder =
    std::function<std::shared_ptr<const FeatureMap>(const Params&, const SignalLookup&, std::size_t signal_count)>;
using FeatureMapTable = TypeTable<FeatureMapBuilder>;

// Policies (targets π and behaviours π_b): fills everything but the name.
using PolicyBuilder = std::function<PolicyDecl(const Params&)>;
using PolicyTable = TypeTable<PolicyBuilder>;

// Environments.
using EnvironmentBuilder = std::function<std::unique_ptr<Environment>(const Params&)>;
using EnvironmentTable = TypeTable<EnvironmentBuilder>;

// Learners: fills the learner fields of a demon (kind, step sizes, traces).
using LearnerBuilder = std::function<void(const Params&, DemonDecl&)>;
using LearnerTable = TypeTable<LearnerBuilder>;

// What the rooms' registrations share: the signal slots of a list of names; and for the
// policy types (targets in questions/, behaviours in answers/, one table joined by the DSL's
// standard registries), the builder of a PolicyKind and the parameters several kinds take.
std::vector<Index> lookup_all(const std::vector<std::string>& names, const SignalLookup& lookup);
PolicyBuilder policy_builder(PolicyKind kind);  // copies the given Params into a PolicyDecl of `kind`
ParamSpec demon_param();                        // `demon`: the demon whose values the policy follows
ParamSpec temperature_param();                  // `temperature` of a softmax

// The learner types: td, gtd, emphatic_td, gq, greedy_gq, off_pac.
const LearnerTable& learner_types();
// The one environment registry, keyed by the `type:` string: the built-ins random_walk, baird,
// mountain_car, continuous_grid_world, replay (recorded experience) and external (time steps
// fed from outside), and whatever registers itself through register_environment before the
// first call (soccer's soccer_roles). tests/core/environments_test.cpp runs every entry.
const EnvironmentTable& environment_types();
// Adds an environment type (soccer/soccer_roles.cpp registers this way).
void register_environment(TypeEntry<EnvironmentBuilder> entry);

}  // namespace horde
