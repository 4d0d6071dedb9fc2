// A compiled, immutable Horde (MuJoCo's mjModel): every name resolved to an index, every
// prediction demon placed in a bank and a trace column. Per-run state lives in HordeState;
// many runs (seeds, threads) can share one model.
#pragma once

#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/banks/prediction_bank.h"
#include "core/environments/signal_table.h"
#include "core/horde/blueprint.h"

namespace horde {

inline constexpr Index kNone = std::numeric_limits<Index>::max();  // "no such index"

// One problem found while compiling: which declaration, which field, what is wrong.
struct ModelError {
  std::string item;     // "demon 'role'", "policy 'explore'", "signal 'dx'", "feature map 'phi'"
  std::string name;     // the declaration's name ("" for the blueprint itself)
  std::string field;    // config key path within it ("answer.features", "question.target", ...)
  std::string message;  // what is wrong and what was expected
};

// Thrown by compile_model with every problem found, not just the first.
class ModelErrors : public std::runtime_error {
 public:
  explicit ModelErrors(std::vector<ModelError> errors);
  const std::vector<ModelError>& errors() const noexcept { return errors_; }

 private:
  std::vector<ModelError> errors_;
};

struct CompiledPolicy {
  PolicyDecl decl;      // as declared
  Index demon = kNone;  // the demon whose values/preferences it reads, if any
};

struct CompiledDemon {
  DemonDecl decl;               // as declared (names kept for messages and records)
  Index features = kNone;       // feature map of φ
  Index actor_features = kNone; // off_pac: feature map of ψ's state features
  Index target = kNone;         // policy π (kNone for greedy_gq, off_pac)
  Index reward = kNone, z = kNone, gamma = kNone, lambda = kNone, interest = kNone;  // signal slots
  Index bank = kNone;           // prediction demons: bank
  Index slot = kNone;           // prediction demons: position in the bank; others: position in solo_demons
};

// One trace column of a bank: the signals and policy that define the trace recursion.
struct CompiledColumn {
  Index gamma, lambda, interest;  // signal slots
  Index target;                   // policy of ρ (td: ignored)
};

struct CompiledBank {
  PredictionKind kind;               // td, gtd or emphatic
  Index features;                    // the shared feature map
  TraceParams trace;                 // the shared trace's parameters
  std::vector<CompiledColumn> columns;
  std::vector<std::size_t> column_sizes;  // demons per column
  std::vector<Index> demons;         // demon ids in bank order (grouped by column)
};

class HordeModel {
 public:
  // Resolves and groups `blueprint` for an environment with these signals and actions.
  // Throws ModelErrors listing every problem.
  HordeModel(HordeBlueprint blueprint, const SignalTable& environment_signals, std::size_t actions);

  std::size_t actions() const noexcept { return actions_; }
  std::size_t environment_signals() const noexcept { return environment_signals_; }  // slots [0, n) of the env
  const std::vector<std::string>& signal_names() const noexcept { return signal_names_; }  // every slot
  const std::vector<SignalDecl>& derived_signals() const noexcept { return blueprint_.signals; }
  std::size_t first_derived_signal() const noexcept { return environment_signals_ + kRuntimeSignals; }
  Index reward_signal() const noexcept { return static_cast<Index>(environment_signals_); }        // "reward"
  Index discount_signal() const noexcept { return static_cast<Index>(environment_signals_ + 1); }  // "discount"
  const std::vector<FeatureDecl>& feature_maps() const noexcept { return blueprint_.features; }
  const std::vector<CompiledPolicy>& policies() const noexcept { return policies_; }
  const std::vector<CompiledDemon>& demons() const noexcept { return demons_; }
  const std::vector<CompiledBank>& banks() const noexcept { return banks_; }
  const std::vector<Index>& solo_demons() const noexcept { return solo_; }  // gq, greedy_gq, off_pac, in order
  Index behaviour() const noexcept { return behaviour_; }                   // the acting policy
  Index find_demon(std::string_view name) const noexcept;                   // kNone if absent
  Index find_signal(std::string_view name) const noexcept;                  // kNone if absent

  static constexpr std::size_t kRuntimeSignals = 2;  // "reward" and "discount" follow the environment's

 private:
  HordeBlueprint blueprint_;
  std::size_t actions_;
  std::size_t environment_signals_;
  std::vector<std::string> signal_names_;
  std::vector<CompiledPolicy> policies_;
  std::vector<CompiledDemon> demons_;
  std::vector<CompiledBank> banks_;
  std::vector<Index> solo_;
  Index behaviour_ = kNone;
};

}  // namespace horde
