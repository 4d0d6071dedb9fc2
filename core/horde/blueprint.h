// The plain-data request from which a Horde model is compiled: what the DSL produces from
// YAML or Lua, and what C++ users and tests may write by hand. Everything refers to other
// parts by name; compile_model() resolves the names, reports every bad reference, and
// groups the demons into banks.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/horde/feature_map.h"
#include "core/horde/signal_function.h"
#include "core/learners/off_pac.h"
#include "core/learners/trace_params.h"
#include "core/real.h"

namespace horde {

// Learner kinds, keyed in configs by the `type:` strings of learner_kind_name().
enum class LearnerKind { td, gtd, emphatic_td, gq, greedy_gq, off_pac };

// A derived signal: a constant, or a function of the signals before it. Every function slot
// of a demon (r, z, γ, λ, I) compiles to a signal, so identical slots are computed once.
struct SignalDecl {
  std::string name;                                // unique among all signals
  std::optional<double> constant;                  // set: the signal is this constant
  std::shared_ptr<const SignalFunction> function;  // else: evaluated every step
};

// A named feature map (one per distinct φ declaration).
struct FeatureDecl {
  std::string name;                         // unique among feature maps
  std::shared_ptr<const FeatureMap> map;    // built by the caller (tile coder, dense, ...)
};

// Policy kinds over the environment's discrete actions.
enum class PolicyKind {
  uniform,          // 1/A each
  fixed,            // `distribution`
  constant_action,  // always `action`
  greedy,           // argmax of `demon`'s action values, ties to the lowest action
  epsilon_greedy,   // greedy with probability 1-ε, uniform ε
  gibbs,            // softmax of `demon`'s preferences / temperature (Off-PAC actor or action values)
  perturbed_gibbs,  // the paper's Off-PAC behaviour (probability, beta)
  function,         // a user function of the signals (e.g. Lua) gives the probabilities
};

// A policy written as a function of the state's signals (the DSL implements it for Lua).
class PolicyFunction {
 public:
  virtual ~PolicyFunction() = default;
  // probs[a] = π(a|s) for the signals of state s; must be >= 0 and sum to 1 (checked by the caller).
  virtual void probabilities(std::span<const double> signals, std::span<Real> probs) const = 0;
  virtual std::string describe() const = 0;  // for messages
};

struct PolicyDecl {
  std::string name;                  // unique among policies
  PolicyKind kind = PolicyKind::uniform;
  std::vector<double> distribution;  // fixed: A probabilities summing to 1
  std::size_t action = 0;            // constant_action
  std::string demon;                 // greedy, epsilon_greedy, gibbs, perturbed_gibbs: a control or GQ demon
  double epsilon = 0.05;             // epsilon_greedy
  double temperature = 1;            // gibbs, perturbed_gibbs
  double probability = 0.01;         // perturbed_gibbs: chance of a perturbation
  double beta = 0.5;                 // perturbed_gibbs: size of the perturbation
  std::shared_ptr<const PolicyFunction> function;  // function
};

struct DemonDecl {
  std::string name;         // unique among demons
  std::string origin;       // where it was declared ("configs/x.yaml:12"), for messages
  LearnerKind learner = LearnerKind::gtd;
  double alpha = 0;         // α (td, emphatic_td), α_v (gtd, off_pac), α_θ (gq, greedy_gq)
  double alpha_w = 0;       // gradient-correction step size (gtd, gq, greedy_gq, off_pac)
  double alpha_u = 0;       // actor step size (off_pac)
  bool step_sizes_per_feature = false;  // α, α_w, α_u are divided by φ's (ψ's for α_u) active-feature count
  TraceParams trace;        // the demon's trace (the critic's for off_pac)
  TraceParams actor_trace;  // off_pac: the actor's trace
  ActorTraceDecay actor_decay = ActorTraceDecay::gamma_lambda;  // off_pac
  std::string features;        // φ: a feature map name (state features; actions are interleaved)
  std::string actor_features;  // off_pac: ψ's state features (empty: same as `features`)
  std::string target;          // π: a policy name (td: must be the behaviour; greedy_gq/off_pac: empty)
  std::string reward;          // r: a signal name
  std::string z;               // z: a signal name (paid on termination)
  std::string gamma;           // γ: a signal name
  std::string lambda;          // λ: a signal name
  std::string interest;        // I: a signal name
  std::vector<double> initial_weights;  // v₀ (θ₀ of action values, interleaved i·A + a; v₀ of off_pac's critic); empty: 0
  double initial_value = 0;             // every prediction starts here: each weight = value / active features of φ
};

struct HordeBlueprint {
  std::vector<SignalDecl> signals;    // derived signals, in evaluation order
  std::vector<FeatureDecl> features;  // feature maps
  std::vector<PolicyDecl> policies;   // policies
  std::vector<DemonDecl> demons;      // demons
  std::string behaviour;              // the policy that chooses the actions
};

const char* learner_kind_name(LearnerKind kind) noexcept;  // "td", "gtd", "emphatic_td", "gq", "greedy_gq", "off_pac"
const char* policy_kind_name(PolicyKind kind) noexcept;    // "uniform", "fixed", ...

}  // namespace horde
