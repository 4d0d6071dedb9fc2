// Library functions that run in C, where the count hook cannot see them, charged to the
// instruction budget before they run: string.find, match, gmatch and gsub (a pattern with k
// repetition items on n bytes may take about (n+1)^(k+1) steps: Lua patterns backtrack), string.rep
// (one instruction per 16 bytes made), table.concat, table.move and table.sort (per element).
// A call that does not fit the budget left fails with the budget error, naming the function
// and the cost, before it starts: a script cannot hang the program in one C call.
#pragma once

#include <cstddef>
#include <string_view>

struct lua_State;

namespace horde {

// An upper bound of the matching steps of Lua pattern `pattern` on `subject_bytes` bytes:
// (n+1)^k for k repetition items (one more for the start positions unless `anchors` and the
// pattern starts with '^'; one fewer when the last item repeats: it never backtracks),
// times 2 per optional item, times the pattern's length.
double pattern_steps(std::size_t subject_bytes, std::string_view pattern, bool anchors);

// Replaces the unbounded functions of the string and table libraries of `state` by charged ones.
void bound_library_costs(lua_State* state);

}  // namespace horde
