// Composition rule, shared by `include:` and templates (`use:`): a later spec overlays an
// earlier one. Maps merge key by key, recursively (new keys are appended, existing keys keep
// their place); lists of named maps (every element a map with a string `name:`, as
// `demons:`) merge element by element by name, new names appended; every other value,
// including any other list, is replaced by the later one.
#pragma once

#include "dsl/spec.h"

namespace horde {

// True for a non-empty list whose elements are all maps with a string `name:`.
bool is_named_list(const Spec& spec);

// Overlays `overlay` onto `base` by the rule above.
void merge_onto(Spec& base, const Spec& overlay);

}  // namespace horde
