// State-action features φ(s, a) derived from state features φ(s) without hashing again:
// state feature i becomes index i·A + a over a state memory M_s, so the A weights of one
// state feature are contiguous (an argmax over 12 actions reads one cache line per feature)
// and every action sees the same tiles. The state's bias feature becomes one bias per action.
//
// Memory: the state-action memory is M_s·A. To match the paper's 10^6 + 1 weights with 12
// actions, give the tile coder a state memory of M/A: state_memory_for(1000001, 12) = 83334,
// so M_s·A = 1000008 >= 10^6 + 1 (10^6 + 1 is not a multiple of 12).
#pragma once

#include <span>

#include "core/real.h"
#include "core/sparse_vector.h"

namespace horde {

// The layout rule every learner uses: weight index of state feature i under action a.
constexpr Index state_action_index(Index i, Index a, Index actions) noexcept { return i * actions + a; }

// The smallest state memory M_s with M_s·actions >= total_memory (ceil(total / actions)).
constexpr Index state_memory_for(Index total_memory, Index actions) noexcept {
  return (total_memory + actions - 1) / actions;
}

class ActionFeatures {
 public:
  // InvalidParameter unless state_memory >= 1, actions >= 1 and state_memory·actions < 2^32.
  ActionFeatures(Index state_memory, Index actions);

  Index actions() const noexcept { return actions_; }            // A
  Index state_memory() const noexcept { return state_memory_; }  // M_s: φ(s) indices are below it
  Index memory() const noexcept { return state_memory_ * actions_; }  // M_s·A: φ(s, a) indices are below it

  // out = φ(s, a): entry (i, x) of `state` becomes (i·A + a, x), in the same order.
  // std::out_of_range if action >= A or an index of `state` is >= M_s; std::length_error if
  // out's capacity is below state.size(). No allocation.
  void encode(const SparseVector& state, Index action, SparseVector& out) const;
  // out[a] = φ(s, a) for every action a; out.size() must be A (std::length_error otherwise).
  void encode_all(const SparseVector& state, std::span<SparseVector> out) const;

 private:
  void check_state(const SparseVector& state) const;  // every index below M_s

  Index state_memory_;  // M_s
  Index actions_;       // A
};

}  // namespace horde
