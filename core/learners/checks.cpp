#include "core/learners/checks.h"

#include <cstdint>
#include <sstream>
#include <stdexcept>

#include "core/check.h"

namespace horde {

void require_indices_below(std::string_view where, std::string_view name, const SparseVector& phi, Index limit) {
  if (phi.empty()) return;
  const Index largest = phi.max_index();
  if (largest < limit) return;
  std::ostringstream msg;
  msg << where << ": " << name << " has index " << largest << " >= memory " << limit;
  throw std::out_of_range(msg.str());
}

void require_action(std::string_view where, Index action, Index actions) {
  if (action < actions) return;
  std::ostringstream msg;
  msg << where << ": action = " << action << ": expected an action in [0, " << actions << ")";
  throw InvalidParameter(msg.str());
}

void require_behaviour_probability(std::string_view where, Real p) {
  if (p > 0 && p <= 1) return;
  std::ostringstream msg;
  msg << where << ": behaviour_prob = " << p << ": expected a probability in (0, 1]";
  throw InvalidParameter(msg.str());
}

void require_rate(std::string_view where, std::string_view name, double value) {
  if (value > 0 && value <= 1) return;
  std::ostringstream msg;
  msg << where << ": " << name << " = " << value << ": expected a value in (0, 1]";
  throw InvalidParameter(msg.str());
}

void require_size(std::string_view where, std::string_view name, std::size_t size, std::size_t expected) {
  if (size == expected) return;
  std::ostringstream msg;
  msg << where << ": " << name << " size = " << size << ": expected " << expected;
  throw InvalidParameter(msg.str());
}

void require_state_action_memory(std::string_view where, Index state_memory, Index actions) {
  require_at_least_one(where, "state_memory", state_memory);
  require_at_least_one(where, "actions", actions);
  const std::uint64_t total = static_cast<std::uint64_t>(state_memory) * actions;
  if (total < (std::uint64_t{1} << 31)) return;
  std::ostringstream msg;
  msg << where << ": state_memory * actions = " << total << ": expected below 2^31";
  throw InvalidParameter(msg.str());
}

}  // namespace horde
