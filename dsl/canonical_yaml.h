// A spec printed as canonical YAML: block style, keys in tree order (which validation sets
// to schema order, then declaration order), reals in their shortest round-trip form,
// strings quoted only when needed, so print → load → print gives the same text. With
// provenance, every value line ends in `# FILE:LINE:COL` (or `# override #k ...`,
// `# default`, `# gen.lua:12 (lua)`).
#pragma once

#include <string>

#include "dsl/spec.h"

namespace horde {

// How to print.
struct PrintOptions {
  bool provenance = false;  // a `# origin` comment on every value line
};

// The spec as a YAML document (a map prints as top-level keys).
std::string print_yaml(const Spec& spec, const PrintOptions& options = {});

// The spec on one line in flow style: `{type: td_lambda, alpha: 0.1}`, `[1, 2]`, `0.5`.
std::string print_flow(const Spec& spec);

}  // namespace horde
