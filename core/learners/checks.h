// Input checks shared by the learners: cheap (one pass over indices at most), with messages
// that name the learner and the offending value.
#pragma once

#include <cstddef>
#include <string_view>

#include "core/real.h"
#include "core/sparse_vector.h"

namespace horde {

// std::out_of_range ("<where>: <name> has index 70 >= memory 64") unless every index of phi < limit.
void require_indices_below(std::string_view where, std::string_view name, const SparseVector& phi, Index limit);
// InvalidParameter unless action < actions.
void require_action(std::string_view where, Index action, Index actions);
// InvalidParameter unless 0 < p <= 1 (a probability the learner divides by).
void require_behaviour_probability(std::string_view where, Real p);
// InvalidParameter ("<where>: <name> = 0: expected a value in (0, 1]") unless 0 < value <= 1.
void require_rate(std::string_view where, std::string_view name, double value);
// InvalidParameter ("<where>: <name> size = 3: expected 8") unless size == expected.
void require_size(std::string_view where, std::string_view name, std::size_t size, std::size_t expected);
// InvalidParameter unless state_memory·actions < 2^31 (the trace's index limit).
void require_state_action_memory(std::string_view where, Index state_memory, Index actions);

}  // namespace horde
