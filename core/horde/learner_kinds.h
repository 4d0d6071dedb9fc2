// One table of learner kinds (blueprint.h: LearnerKind): each kind's name, its traits and how
// the runtime builds it, in one row of core/horde/learner_kinds.cpp. The compiler
// (model.cpp), the runtime (horde.cpp), the schema (learner_types()) and the tools read the
// traits from here instead of switching on the kind. A new learner: its files in
// core/learners/ and one row (plus, for a solo kind, its SoloLearner adapter beside the row).
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "core/banks/prediction_bank.h"
#include "core/horde/blueprint.h"
#include "core/horde/type_table.h"
#include "core/learners/lazy_trace.h"
#include "core/learners/transition.h"
#include "core/real.h"
#include "core/sparse_vector.h"

namespace horde {

class StateReader;  // core/horde/state_archive.h
class StateWriter;

// What Horde::learn hands a solo learner for one step.
struct SoloStep {
  const SparseVector& phi;            // φ(S_t)
  const SparseVector& phi_next;       // φ(S_{t+1})
  const SparseVector& actor_phi;      // ψ(S_t), an actor's state features (else φ(S_t))
  Index action;                       // A_t
  Real behaviour_prob;                // π_b(A_t|S_t)
  std::span<const Real> next_target;  // π(·|S_{t+1}) of the target policy (kinds that need it; else empty)
  Transition t;                       // the step's scalars; ρ set for kinds with a target policy
};

// A demon that runs on its own, not in a bank: what Horde calls, whatever the kind.
class SoloLearner {
 public:
  virtual ~SoloLearner() = default;
  virtual void start_episode() = 0;                                        // clears the traces
  virtual Real predict(const SparseVector& phi, Index action) const = 0;   // the demon's prediction at (S, A)
  virtual Real update(const SoloStep& step) = 0;                           // one step; returns δ
  // What a greedy, ε-greedy or Gibbs policy that reads this demon gets: its action values at φ,
  // or an actor's preferences at ψ (out.size() = A).
  virtual void action_values(const SparseVector& phi, const SparseVector& actor_phi, std::span<Real> out) const = 0;
  virtual std::span<const Real> weights() const = 0;              // the weights initial_weights sets (an actor-critic's critic)
  virtual void set_weights(std::span<const Real> weights) = 0;    // those weights = weights
  virtual const LazyTrace& trace() const = 0;                     // their trace (RUPEE's input)
  virtual void share_weights_of(const SoloLearner& owner) = 0;    // parameter sharing with a learner of the same kind
  virtual void begin_turn() = 0;                                  // before a turn on shared weights
  virtual void end_turn() = 0;                                    // after it
  virtual void save(StateWriter& out) const = 0;                  // checkpoints (core/learners/learner_state.cpp)
  virtual void load(StateReader& in) = 0;
};

// What a row's make() builds a solo learner from.
struct SoloParams {
  const DemonDecl& decl;  // step sizes (per-feature division applied), traces
  Index memory;           // φ's memory (state features)
  Index actor_memory;     // ψ's memory (actor kinds), else 0
  Index actions;          // A
};

struct LearnerKindInfo {
  LearnerKind kind;
  const char* name;                    // the `type:` of a config; what messages and `horde list` print
  const char* doc;                     // one line for `horde list`
  std::optional<PredictionKind> bank;  // a prediction kind runs in a bank of this kind (core/banks/); the others solo
  bool action_values;                  // weights per (feature, action), interleaved i·A + a (initial_weights, RUPEE, memory)
  bool own_target;                     // a controller: learns its own target policy (no question.target)
  bool on_policy;                      // its target is the behaviour (td)
  bool has_w;                          // gradient-correction weights w (alpha_w)
  bool actor;                          // an actor: features ψ, alpha_u, an actor trace (off_pac)
  std::vector<ParamSpec> params;       // the keys of its `learner:` (type aside)
  std::unique_ptr<SoloLearner> (*make)(const SoloParams&);  // builds it; null for bank kinds

  bool solo() const noexcept { return !bank; }
  // π(·|S_{t+1}) of its target policy is needed before its update (gq).
  bool needs_next_policies() const noexcept { return solo() && !own_target; }
  // A greedy, ε-greedy or Gibbs policy may read it: it has action values or preferences.
  bool readable_by_policies() const noexcept { return solo(); }
};

const std::vector<LearnerKindInfo>& learner_kinds();  // every kind, in LearnerKind order (horde list's order)
const LearnerKindInfo& learner_kind(LearnerKind kind);  // its row

}  // namespace horde
