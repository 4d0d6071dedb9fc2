// Demon families declared once: `templates: {NAME: {...}}` holds partial demons, and a demon
// with `use: NAME` (or a list of names) starts from those templates, merged in order, with
// its own values on top (merge.h rules). Templates may `use:` other templates. Expansion
// removes `templates:` and every `use:`, so the resolved config lists complete demons.
#pragma once

#include "dsl/diagnostics.h"
#include "dsl/key_path.h"
#include "dsl/spec.h"

namespace horde {

// Expands `use:` in every element of `demons:`; unknown templates and cycles are reported.
void expand_templates(Spec& root, Diagnostics& diagnostics);

// The key path of the i-th demon: `demons.NAME` when it has a name, else `demons[i]`.
KeyPath demon_path(const Spec& demon, std::size_t index);

}  // namespace horde
