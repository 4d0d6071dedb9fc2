// Hydra-style command-line overrides of a composed config:
//   key=value    set an existing key (an error, with "did you mean", if there is none)
//   +key=value   add a key that is not there (an error if it is)
//   ++key=value  set or add
//   ~key         delete
// Keys are dotted paths with list indices and element names: `demons[2].answer.lambda=0.4`,
// `demons.role.answer.lambda=0.4`, `signals[ball.x]=...`. Values are YAML (`x=[1, 2]`,
// `x={a: 1}`, `x=0.4`, `x=hello`). Every value an override writes is located at
// "override #k `text`".
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "dsl/diagnostics.h"
#include "dsl/key_path.h"
#include "dsl/spec.h"

namespace horde {

struct Override {
  enum class Action { set, add, set_or_add, remove };
  Action action = Action::set;
  KeyPath path;
  Spec value;            // what set/add write (unused by remove)
  SourceLocation where;  // "override #k `text`"
};

// Parses the k-th (1-based) override; nullopt (error reported) when malformed.
std::optional<Override> parse_override(std::string_view text, int index, Diagnostics& diagnostics);

// Says whether a key missing from the tree exists anyway (a demon's key inherited from its
// template), so that `key=value` may set it.
using ExistsElsewhere = std::function<bool(const KeyPath& path)>;

// Applies one override to `root`; false (error reported at the override) when it cannot.
bool apply_override(Spec& root, const Override& change, Diagnostics& diagnostics,
                    const ExistsElsewhere& exists_elsewhere = {});

}  // namespace horde
