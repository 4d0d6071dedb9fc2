// Key-by-key difference of two resolved configs, one line per difference in traversal
// order: `~ path: before -> after` (changed), `+ path: value` (only in the second),
// `- path: value` (only in the first). Lists of named maps (demons) are matched by name,
// so adding or reordering demons shows only what really changed; other lists by index.
#pragma once

#include <string>
#include <vector>

#include "dsl/spec.h"

namespace horde {

// The differences from `before` to `after` (empty when they are equal).
std::vector<std::string> diff_specs(const Spec& before, const Spec& after);

}  // namespace horde
