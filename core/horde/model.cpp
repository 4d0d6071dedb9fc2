#include "core/horde/model.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>
#include <tuple>

#include "core/horde/learner_kinds.h"

namespace horde {
namespace {

std::string join_errors(const std::vector<ModelError>& errors) {
  std::ostringstream out;
  for (const auto& e : errors) {
    out << e.item;
    if (!e.field.empty()) out << " (" << e.field << ")";
    out << ": " << e.message << "\n";
  }
  return out.str();
}

// Finds names in a list, recording an error (with the known names) when one is missing.
template <class Names>
std::string known_list(const Names& names) {
  std::ostringstream out;
  std::size_t shown = 0;
  for (const auto& n : names) {
    if (shown == 12) {
      out << ", ...";
      break;
    }
    out << (shown++ ? ", " : "") << "'" << n << "'";
  }
  return shown ? out.str() : "none";
}

class Compiler {
 public:
  std::vector<ModelError> errors;

  void error(std::string item, std::string name, std::string field, std::string message) {
    errors.push_back({std::move(item), std::move(name), std::move(field), std::move(message)});
  }

  // Index of `name` in `names`, or kNone with an error naming `what` and the known names.
  Index lookup(const std::vector<std::string>& names, const std::string& name, const char* what,
               const std::string& item, const std::string& owner, const std::string& field) {
    auto it = std::find(names.begin(), names.end(), name);
    if (it != names.end()) return static_cast<Index>(it - names.begin());
    if (name.empty())
      error(item, owner, field, std::string("missing ") + what);
    else
      error(item, owner, field, std::string("unknown ") + what + " '" + name + "' (known: " + known_list(names) + ")");
    return kNone;
  }

  void check_unique(const std::vector<std::string>& names, const char* item) {
    std::map<std::string, int> seen;
    for (const auto& n : names)
      if (++seen[n] == 2) error(std::string(item) + " '" + n + "'", n, "name", "declared more than once");
  }
};

template <class Decl>
std::vector<std::string> names_of(const std::vector<Decl>& decls) {
  std::vector<std::string> names;
  for (const auto& d : decls) names.push_back(d.name);
  return names;
}

// "gq, greedy_gq or off_pac": the kinds a greedy, ε-greedy or Gibbs policy may read.
std::string policy_readable_kinds() {
  std::vector<const char*> names;
  for (const LearnerKindInfo& k : learner_kinds())
    if (k.readable_by_policies()) names.push_back(k.name);
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i)
    text += std::string(i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return text;
}

void check_step_sizes(Compiler& c, const std::string& item, const DemonDecl& d) {
  auto positive = [&](double x, const char* field) {
    if (!(x > 0) || !std::isfinite(x))
      c.error(item, d.name, field, "step size " + std::to_string(x) + ": expected a finite value > 0");
  };
  auto non_negative = [&](double x, const char* field) {
    if (!(x >= 0) || !std::isfinite(x))
      c.error(item, d.name, field, "step size " + std::to_string(x) + ": expected a finite value >= 0");
  };
  positive(d.alpha, "learner.alpha");
  const LearnerKindInfo& kind = learner_kind(d.learner);
  if (kind.has_w) non_negative(d.alpha_w, "learner.alpha_w");
  if (kind.actor) positive(d.alpha_u, "learner.alpha_u");
}

// initial_weights, when given, has one finite value per weight: φ's features, times the
// actions for action values (the interleaved layout i·A + a).
void check_initial_weights(Compiler& c, const std::string& item, const DemonDecl& d, const FeatureMap* map,
                           std::size_t actions) {
  if (!d.initial_weights.empty() && d.initial_value != 0)
    c.error(item, d.name, "learner.initial_value", "give initial_weights or initial_value, not both");
  if (!std::isfinite(d.initial_value)) c.error(item, d.name, "learner.initial_value", "must be finite");
  if (d.initial_weights.empty() || !map) return;
  const bool action_values = learner_kind(d.learner).action_values;
  const std::size_t expected = static_cast<std::size_t>(map->memory()) * (action_values ? actions : 1);
  if (d.initial_weights.size() != expected) {
    std::string what = "has " + std::to_string(d.initial_weights.size()) + " values: expected " +
                       std::to_string(expected) + " (one per feature of '" + d.features + "'";
    what.append(action_values ? " and action, in the order feature·actions + action)" : ")");
    c.error(item, d.name, "learner.initial_weights", what);
    return;
  }
  for (std::size_t i = 0; i < expected; ++i)
    if (!std::isfinite(d.initial_weights[i])) {
      c.error(item, d.name, "learner.initial_weights",
              "value " + std::to_string(i) + " is " + std::to_string(d.initial_weights[i]) + ": expected a finite number");
      return;
    }
}

}  // namespace

ModelErrors::ModelErrors(std::vector<ModelError> errors)
    : std::runtime_error(join_errors(errors)), errors_(std::move(errors)) {}

const char* policy_kind_name(PolicyKind kind) noexcept {
  switch (kind) {
    case PolicyKind::uniform: return "uniform";
    case PolicyKind::fixed: return "fixed";
    case PolicyKind::constant_action: return "constant_action";
    case PolicyKind::greedy: return "greedy";
    case PolicyKind::epsilon_greedy: return "epsilon_greedy";
    case PolicyKind::gibbs: return "gibbs";
    case PolicyKind::perturbed_gibbs: return "perturbed_gibbs";
    case PolicyKind::function: return "function";
  }
  return "?";
}

HordeModel::HordeModel(HordeBlueprint blueprint, const SignalTable& environment_signals, std::size_t actions)
    : blueprint_(std::move(blueprint)), actions_(actions), environment_signals_(environment_signals.size()) {
  Compiler c;
  if (actions_ == 0) c.error("environment", "", "", "has no actions");

  // Signals: the environment's, then "reward" and "discount", then the derived ones.
  signal_names_ = environment_signals.names();
  for (const char* runtime : {"reward", "discount"}) {
    if (environment_signals.find(runtime))
      c.error("environment", "", "", std::string("defines a signal '") + runtime + "', a name the runtime reserves");
    signal_names_.push_back(runtime);
  }
  for (const auto& s : blueprint_.signals) {
    if (!s.constant && !s.function) c.error("signal '" + s.name + "'", s.name, "", "has neither a constant nor a function");
    signal_names_.push_back(s.name);
  }
  c.check_unique(signal_names_, "signal");
  const auto feature_names = names_of(blueprint_.features);
  const auto policy_names = names_of(blueprint_.policies);
  const auto demon_names = names_of(blueprint_.demons);
  c.check_unique(feature_names, "feature map");
  c.check_unique(policy_names, "policy");
  c.check_unique(demon_names, "demon");
  for (const auto& f : blueprint_.features)
    if (!f.map) c.error("feature map '" + f.name + "'", f.name, "", "has no map");

  // Demons: resolve every name.
  demons_.reserve(blueprint_.demons.size());
  for (const auto& d : blueprint_.demons) {
    const std::string item = "demon '" + d.name + "'";
    CompiledDemon cd;
    cd.decl = d;
    cd.features = c.lookup(feature_names, d.features, "feature map", item, d.name, "answer.features");
    const LearnerKindInfo& kind = learner_kind(d.learner);
    if (kind.actor)
      cd.actor_features = d.actor_features.empty()
                              ? cd.features
                              : c.lookup(feature_names, d.actor_features, "feature map", item, d.name,
                                         "answer.actor_features");
    if (!kind.own_target) {
      const std::string target = d.target.empty() && kind.on_policy ? blueprint_.behaviour : d.target;
      cd.target = c.lookup(policy_names, target, "policy", item, d.name, "question.target");
    } else if (!d.target.empty()) {
      c.error(item, d.name, "question.target",
              std::string("a ") + kind.name + " demon learns its own target policy; remove it");
    }
    cd.reward = c.lookup(signal_names_, d.reward, "signal", item, d.name, "question.r");
    cd.z = c.lookup(signal_names_, d.z, "signal", item, d.name, "question.z");
    cd.gamma = c.lookup(signal_names_, d.gamma, "signal", item, d.name, "question.gamma");
    cd.lambda = c.lookup(signal_names_, d.lambda, "signal", item, d.name, "answer.lambda");
    cd.interest = c.lookup(signal_names_, d.interest, "signal", item, d.name, "answer.interest");
    check_step_sizes(c, item, d);
    if (d.step_sizes_per_feature && cd.features != kNone && blueprint_.features[cd.features].map) {
      const double active = static_cast<double>(blueprint_.features[cd.features].map->max_active());
      cd.decl.alpha /= active;
      cd.decl.alpha_w /= active;
      const Index actor = cd.actor_features != kNone ? cd.actor_features : cd.features;
      if (blueprint_.features[actor].map)
        cd.decl.alpha_u /= static_cast<double>(blueprint_.features[actor].map->max_active());
      cd.decl.step_sizes_per_feature = false;  // applied
    }
    check_initial_weights(c, item, d, cd.features != kNone ? blueprint_.features[cd.features].map.get() : nullptr,
                          actions_);
    try {
      validate("trace", d.trace);
    } catch (const std::exception& e) {
      c.error(item, d.name, "learner.trace", e.what());
    }
    demons_.push_back(std::move(cd));
  }

  // Policies: the demons they read must provide values (greedy, ε-greedy) or preferences (Gibbs).
  for (const auto& p : blueprint_.policies) {
    const std::string item = "policy '" + p.name + "'";
    CompiledPolicy cp{p, kNone};
    switch (p.kind) {
      case PolicyKind::fixed: {
        double sum = 0;
        bool negative = false;
        for (double x : p.distribution) {
          sum += x;
          negative = negative || !(x >= 0);
        }
        if (p.distribution.size() != actions_)
          c.error(item, p.name, "distribution",
                  "has " + std::to_string(p.distribution.size()) + " probabilities: expected " +
                      std::to_string(actions_) + " (one per action)");
        else if (negative || std::abs(sum - 1) > 1e-9)
          c.error(item, p.name, "distribution", "expected non-negative probabilities summing to 1");
        break;
      }
      case PolicyKind::constant_action:
        if (p.action >= actions_)
          c.error(item, p.name, "action",
                  "action " + std::to_string(p.action) + ": expected one of 0.." + std::to_string(actions_ - 1));
        break;
      case PolicyKind::greedy:
      case PolicyKind::epsilon_greedy:
      case PolicyKind::gibbs:
      case PolicyKind::perturbed_gibbs: {
        cp.demon = c.lookup(demon_names, p.demon, "demon", item, p.name, "demon");
        if (cp.demon != kNone) {
          const LearnerKindInfo& k = learner_kind(blueprint_.demons[cp.demon].learner);
          if (!k.readable_by_policies())
            c.error(item, p.name, "demon",
                    "demon '" + p.demon + "' is a " + k.name + " demon: expected a " + policy_readable_kinds() +
                        " demon (one with action values or preferences)");
        }
        if (p.kind == PolicyKind::epsilon_greedy && !(p.epsilon >= 0 && p.epsilon <= 1))
          c.error(item, p.name, "epsilon", "epsilon " + std::to_string(p.epsilon) + ": expected a value in [0, 1]");
        if ((p.kind == PolicyKind::gibbs || p.kind == PolicyKind::perturbed_gibbs) &&
            !(p.temperature > 0 && std::isfinite(p.temperature)))
          c.error(item, p.name, "temperature", "expected a finite value > 0");
        if (p.kind == PolicyKind::perturbed_gibbs && !(p.probability >= 0 && p.probability <= 1))
          c.error(item, p.name, "probability", "expected a value in [0, 1]");
        break;
      }
      case PolicyKind::function:
        if (!p.function) c.error(item, p.name, "", "has no function");
        break;
      case PolicyKind::uniform: break;
    }
    policies_.push_back(std::move(cp));
  }
  behaviour_ = c.lookup(policy_names, blueprint_.behaviour, "policy", "behaviour", "", "behaviour");
  for (auto& d : demons_)
    if (learner_kind(d.decl.learner).on_policy && d.target != kNone && d.target != behaviour_)
      c.error("demon '" + d.decl.name + "'", d.decl.name, "question.target",
              std::string("a ") + learner_kind(d.decl.learner).name +
                  " demon is on-policy: its target must be the behaviour '" + blueprint_.behaviour +
                  "' (use gtd for another target)");
  if (!c.errors.empty()) throw ModelErrors(std::move(c.errors));

  // Banks: prediction demons grouped by (φ, kind, trace); columns by (γ, λ, I, π).
  std::map<std::tuple<Index, int, std::size_t, double, int>, Index> bank_of;
  std::vector<std::vector<std::pair<Index, Index>>> members;  // per bank: (column, demon)
  for (Index id = 0; id < demons_.size(); ++id) {
    CompiledDemon& d = demons_[id];
    const LearnerKindInfo& kind = learner_kind(d.decl.learner);
    if (kind.solo()) {
      d.slot = static_cast<Index>(solo_.size());
      solo_.push_back(id);
      continue;
    }
    const auto key = std::make_tuple(d.features, static_cast<int>(d.decl.learner), d.decl.trace.cap,
                                     static_cast<double>(d.decl.trace.threshold), static_cast<int>(d.decl.trace.kind));
    auto [it, fresh] = bank_of.emplace(key, static_cast<Index>(banks_.size()));
    if (fresh) {
      banks_.push_back({*kind.bank, d.features, d.decl.trace, {}, {}, {}});
      members.emplace_back();
    }
    CompiledBank& bank = banks_[it->second];
    const Index target = kind.on_policy ? kNone : d.target;
    CompiledColumn column{d.gamma, d.lambda, d.interest, target};
    auto same = [&](const CompiledColumn& x) {
      return x.gamma == column.gamma && x.lambda == column.lambda && x.interest == column.interest &&
             x.target == column.target;
    };
    auto col = std::find_if(bank.columns.begin(), bank.columns.end(), same);
    if (col == bank.columns.end()) col = bank.columns.insert(bank.columns.end(), column);
    d.bank = it->second;
    members[it->second].emplace_back(static_cast<Index>(col - bank.columns.begin()), id);
  }
  for (std::size_t b = 0; b < banks_.size(); ++b) {
    auto& m = members[b];
    std::stable_sort(m.begin(), m.end(), [](auto& x, auto& y) { return x.first < y.first; });
    banks_[b].column_sizes.assign(banks_[b].columns.size(), 0);
    for (auto [col, id] : m) {
      demons_[id].slot = static_cast<Index>(banks_[b].demons.size());
      banks_[b].demons.push_back(id);
      ++banks_[b].column_sizes[col];
    }
  }
}

Index HordeModel::find_demon(std::string_view name) const noexcept {
  for (Index i = 0; i < demons_.size(); ++i)
    if (demons_[i].decl.name == name) return i;
  return kNone;
}

Index HordeModel::find_signal(std::string_view name) const noexcept {
  for (Index i = 0; i < signal_names_.size(); ++i)
    if (signal_names_[i] == name) return i;
  return kNone;
}

}  // namespace horde
