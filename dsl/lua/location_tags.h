// Lua tables do not know where they were written, so a Lua config can say it: the helpers
// `horde.demon{...}` and `horde.table{...}` return their table unchanged after recording
// the file:line of the call in a weak table. The converter locates a tagged table (and
// everything inside it that has no tag of its own) there; untagged values get the file only.
#pragma once

#include <optional>

#include "dsl/source_location.h"

struct lua_State;

namespace horde {

// Installs the global table `horde` with `demon` and `table` into a sandboxed state.
void install_location_helpers(lua_State* state);

// The recorded location of the table at `index`, if it was passed through a helper.
std::optional<SourceLocation> tagged_location(lua_State* state, int index);

}  // namespace horde
