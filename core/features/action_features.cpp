#include "core/features/action_features.h"

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/check.h"

namespace horde {
namespace {

void check_capacity(const SparseVector& state, const SparseVector& out, const char* where) {
  if (out.capacity() < state.size())
    throw std::length_error(std::string(where) + ": output capacity " + std::to_string(out.capacity()) +
                            " is below the " + std::to_string(state.size()) + " state features");
}

}  // namespace

ActionFeatures::ActionFeatures(Index state_memory, Index actions) : state_memory_(state_memory), actions_(actions) {
  require_at_least_one("ActionFeatures", "state_memory", state_memory);
  require_at_least_one("ActionFeatures", "actions", actions);
  const std::uint64_t total = static_cast<std::uint64_t>(state_memory) * actions;
  if (total > std::numeric_limits<Index>::max())
    throw InvalidParameter("ActionFeatures: state_memory * actions = " + std::to_string(total) +
                           ": expected a state-action memory below 2^32 (Index is 32 bits)");
}

void ActionFeatures::check_state(const SparseVector& state) const {
  for (std::size_t k = 0; k < state.size(); ++k)
    if (state.index(k) >= state_memory_)
      throw std::out_of_range("ActionFeatures: state feature index " + std::to_string(state.index(k)) +
                              " is not below state_memory = " + std::to_string(state_memory_));
}

void ActionFeatures::encode(const SparseVector& state, Index action, SparseVector& out) const {
  if (action >= actions_)
    throw std::out_of_range("ActionFeatures::encode: action " + std::to_string(action) +
                            " is not below actions = " + std::to_string(actions_));
  check_capacity(state, out, "ActionFeatures::encode");
  check_state(state);
  out.clear();
  for (std::size_t k = 0; k < state.size(); ++k)
    out.push(state_action_index(state.index(k), action, actions_), state.value(k));
}

void ActionFeatures::encode_all(const SparseVector& state, std::span<SparseVector> out) const {
  if (out.size() != actions_)
    throw std::length_error("ActionFeatures::encode_all: " + std::to_string(out.size()) +
                            " output vectors given, expected actions = " + std::to_string(actions_));
  for (const SparseVector& v : out) check_capacity(state, v, "ActionFeatures::encode_all");
  check_state(state);
  for (Index a = 0; a < actions_; ++a) {
    SparseVector& v = out[a];
    v.clear();
    for (std::size_t k = 0; k < state.size(); ++k)
      v.push(state_action_index(state.index(k), a, actions_), state.value(k));
  }
}

}  // namespace horde
