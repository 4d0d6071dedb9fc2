// The answer functions a demon's answer {behaviour π_b, interest I, features φ, λ} may name
// by `type:`. Behaviours are policies (core/horde policy_types()); I and λ are scalar
// functions of the state (the common ones every slot accepts); feature maps φ are
// tile_coder (hashed tile coding, the paper's layout by default), dense (signals as
// feature values), one_hot (tabular) and table (explicit rows, e.g. Baird's features).
#pragma once

#include "core/horde/builders.h"

namespace horde {

const SignalFunctionTable& answer_functions();  // for I and λ
const FeatureMapTable& feature_map_types();     // for φ

}  // namespace horde
