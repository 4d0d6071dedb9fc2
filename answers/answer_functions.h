// The answer functions: what a demon's answer {behaviour π_b, interest I, features φ, λ} may
// name by `type:`. One concept per file, each registering its `type:` name here:
//   feature maps φ — tile_coder (hashed tile coding, the paper's layout by default), dense
//   (signals as feature values), one_hot (tabular), table (explicit rows, Baird's features);
//   behaviours π_b — uniform, fixed (Baird's dashed/solid mix), epsilon_greedy,
//   perturbed_gibbs (the paper's Off-PAC behaviour).
// I and λ accept the scalar functions of questions/ (their vocabulary is the question's: the
// cumulant's arithmetic, events, terminations); dsl/standard_registries.cpp joins them, and
// these behaviours with the targets of questions/, into the tables the slots use.
#pragma once

#include "core/horde/builders.h"

namespace horde {

const FeatureMapTable& feature_map_types();  // for φ, in registration order

// The registrations, one per file (answers/NAME.cpp).
TypeEntry<FeatureMapBuilder> tile_coder_features();
TypeEntry<FeatureMapBuilder> dense_features();
TypeEntry<FeatureMapBuilder> one_hot_features();
TypeEntry<FeatureMapBuilder> table_features();
TypeEntry<PolicyBuilder> uniform_policy();
TypeEntry<PolicyBuilder> fixed_policy();
TypeEntry<PolicyBuilder> epsilon_greedy_policy();
TypeEntry<PolicyBuilder> perturbed_gibbs_policy();

}  // namespace horde
