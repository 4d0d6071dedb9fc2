// The table of learner kinds (learner_kinds.h): one row per kind with its traits, its
// parameters and, for a solo kind, how the runtime builds it; learner_types(), the schema's
// table of `learner: {type: ...}`, is made from it. Step sizes may be given per active feature
// (`per_feature: true`), as the paper writes them (α = 0.01 / active features): the model
// divides by φ's active count.
#include "core/horde/learner_kinds.h"

#include <stdexcept>
#include <string>

#include "core/horde/builders.h"
#include "core/horde/state_archive.h"
#include "core/learners/gq_lambda.h"
#include "core/learners/greedy_gq.h"
#include "core/learners/off_pac.h"

namespace horde {
namespace {

// ---- parameters ----

std::vector<ParamSpec> trace_params(const std::string& prefix, const std::string& what) {
  return {bounded(integer_param(prefix + "cap", "most stored entries of the " + what, 2000), 1, std::nullopt),
          bounded(number_param(prefix + "threshold", "entries of the " + what + " below this magnitude are dropped",
                               1e-8),
                  0, std::nullopt),
          text_param(prefix + "kind", "accumulating or replacing " + what, {"accumulating", "replacing"},
                     "accumulating")};
}

TraceParams read_trace(const Params& p, const std::string& prefix) {
  TraceParams t;
  t.cap = static_cast<std::size_t>(p.integer(prefix + "cap"));
  t.threshold = static_cast<Real>(p.number(prefix + "threshold"));
  t.kind = p.text(prefix + "kind") == "replacing" ? TraceKind::replacing : TraceKind::accumulating;
  return t;
}

std::vector<ParamSpec> with(std::vector<ParamSpec> a, const std::vector<ParamSpec>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

ParamSpec alpha(const std::string& name, const std::string& doc) {
  return bounded(required(number_param(name, doc)), 0.0, std::nullopt, true);
}

ParamSpec alpha_w(double fallback) {
  return bounded(number_param("alpha_w", "step size of the gradient-correction weights w", fallback), 0.0,
                 std::nullopt);
}

ParamSpec per_feature() {
  return boolean_param("per_feature", "step sizes are divided by the number of active features of φ", false);
}

ParamSpec initial_weights() {
  return typed_param("initial_weights", ParamSpec::Type::numbers,
                     "starting weights, one per feature of φ (× actions for action values); default all 0", false);
}

ParamSpec initial_value() {
  return number_param("initial_value",
                      "every prediction starts at this value (each weight = value / active features of φ, exact for tile "
                      "coding; e.g. a pessimistic −1/(1−γ) instead of optimistic zeros); not with initial_weights",
                      0.0);
}

// ---- the solo learners behind one interface ----

// The members every solo learner has under the same name.
template <class Learner, class Self>
class Adapter : public SoloLearner {
 public:
  template <class Params>
  explicit Adapter(const Params& p) : learner_(p) {}
  void start_episode() override { learner_.start_episode(); }
  void share_weights_of(const SoloLearner& owner) override {
    learner_.share_weights_of(dynamic_cast<const Self&>(owner).learner_);  // the same model: the same kind
  }
  void begin_turn() override { learner_.begin_turn(); }
  void end_turn() override { learner_.end_turn(); }
  void save(StateWriter& out) const override { learner_.save(out); }
  void load(StateReader& in) override { learner_.load(in); }

 protected:
  Learner learner_;
};

// Action values θᵀφ(s, a): GQ(λ) and Greedy-GQ(λ).
template <class Learner, class Self>
class ActionValues : public Adapter<Learner, Self> {
 public:
  using Adapter<Learner, Self>::Adapter;
  Real predict(const SparseVector& phi, Index action) const override { return this->learner_.predict(phi, action); }
  void action_values(const SparseVector& phi, const SparseVector&, std::span<Real> out) const override {
    this->learner_.action_values(phi, out);
  }
  std::span<const Real> weights() const override { return this->learner_.weights(); }
  void set_weights(std::span<const Real> w) override { this->learner_.set_weights(w); }
  const LazyTrace& trace() const override { return this->learner_.trace(); }
};

class GQSolo final : public ActionValues<GQLambda, GQSolo> {
 public:
  using ActionValues::ActionValues;
  Real update(const SoloStep& s) override { return learner_.update(s.phi, s.action, s.next_target, s.phi_next, s.t); }
};

class GreedyGQSolo final : public ActionValues<GreedyGQ, GreedyGQSolo> {
 public:
  using ActionValues::ActionValues;
  Real update(const SoloStep& s) override { return learner_.update(s.phi, s.action, s.behaviour_prob, s.phi_next, s.t); }
};

class OffPACSolo final : public Adapter<OffPAC, OffPACSolo> {
 public:
  using Adapter::Adapter;
  Real predict(const SparseVector& phi, Index) const override { return learner_.predict(phi); }  // the critic's vᵀφ
  Real update(const SoloStep& s) override {
    return learner_.update(s.phi, s.phi_next, s.actor_phi, s.action, s.behaviour_prob, s.t);
  }
  void action_values(const SparseVector&, const SparseVector& actor_phi, std::span<Real> out) const override {
    learner_.preferences(actor_phi, out);
  }
  std::span<const Real> weights() const override { return learner_.critic_weights(); }
  void set_weights(std::span<const Real> w) override { learner_.set_critic_weights(w); }
  const LazyTrace& trace() const override { return learner_.critic_trace(); }
};

std::unique_ptr<SoloLearner> make_gq(const SoloParams& p) {
  const auto alpha = static_cast<Real>(p.decl.alpha), alpha_w = static_cast<Real>(p.decl.alpha_w);
  return std::make_unique<GQSolo>(GQLambdaParams{p.memory, p.actions, alpha, alpha_w, p.decl.trace});
}

std::unique_ptr<SoloLearner> make_greedy_gq(const SoloParams& p) {
  const auto alpha = static_cast<Real>(p.decl.alpha), alpha_w = static_cast<Real>(p.decl.alpha_w);
  return std::make_unique<GreedyGQSolo>(GreedyGQParams{p.memory, p.actions, alpha, alpha_w, p.decl.trace});
}

std::unique_ptr<SoloLearner> make_off_pac(const SoloParams& p) {
  OffPACParams o;
  o.critic_memory = p.memory;
  o.actor_state_memory = p.actor_memory;
  o.actions = p.actions;
  o.alpha_v = static_cast<Real>(p.decl.alpha);
  o.alpha_w = static_cast<Real>(p.decl.alpha_w);
  o.alpha_u = static_cast<Real>(p.decl.alpha_u);
  o.critic_trace = p.decl.trace;
  o.actor_trace = p.decl.actor_trace;
  o.actor_decay = p.decl.actor_decay;
  return std::make_unique<OffPACSolo>(o);
}

// ---- the table ----

std::vector<LearnerKindInfo> make_kinds() {
  const auto trace = trace_params("trace_", "trace");
  using K = LearnerKind;
  using P = PredictionKind;
  // kind, name, doc, bank, action_values, own_target, on_policy, has_w, actor, params, make
  std::vector<LearnerKindInfo> k;
  k.push_back({K::td, "td", "TD(λ), on-policy state-value prediction (nexting)", P::td, false, false, true, false, false,
               with({alpha("alpha", "step size α"), per_feature(), initial_weights(), initial_value()}, trace), nullptr});
  k.push_back({K::gtd, "gtd", "GTD(λ), off-policy state-value prediction", P::gtd, false, false, false, true, false,
               with({alpha("alpha", "step size α_v of the values"), alpha_w(0), per_feature(), initial_weights(),
                     initial_value()},
                    trace),
               nullptr});
  k.push_back({K::emphatic_td, "emphatic_td",
               "emphatic TD(λ) (Sutton, Mahmood & White 2016), off-policy prediction with interest", P::emphatic, false,
               false, false, false, false,
               with({alpha("alpha", "step size α"), per_feature(), initial_weights(), initial_value()}, trace), nullptr});
  k.push_back({K::gq, "gq", "GQ(λ), off-policy action-value prediction for any target policy", std::nullopt, true, false,
               false, true, false,
               with({alpha("alpha", "step size α_θ"), alpha_w(0), per_feature(), initial_weights(), initial_value()},
                    trace),
               make_gq});
  k.push_back({K::greedy_gq, "greedy_gq", "Greedy-GQ(λ), off-policy control (the paper's Algorithm 1)", std::nullopt,
               true, true, false, true, false,
               with({alpha("alpha", "step size α_θ"), alpha_w(0), per_feature(), initial_weights(), initial_value()},
                    trace),
               make_greedy_gq});
  k.push_back({K::off_pac, "off_pac", "Off-PAC, off-policy actor-critic with a Gibbs actor (the paper's Algorithm 2)",
               std::nullopt, false, true, false, true, true,
               with(with({alpha("alpha", "critic step size α_v"), alpha_w(0), alpha("alpha_u", "actor step size α_u"),
                          per_feature(), initial_weights(), initial_value(),
                          text_param("actor_decay", "actor trace decay: γλ (default), γ(S_t)λ(S_t+1) as printed, or λ",
                                     {"gamma_lambda", "gamma_lambda_next", "lambda"}, "gamma_lambda")},
                         trace),
                    trace_params("actor_trace_", "actor trace")),
               make_off_pac});
  for (std::size_t i = 0; i < k.size(); ++i)
    if (static_cast<std::size_t>(k[i].kind) != i) throw std::logic_error("learner kinds out of LearnerKind order");
  return k;
}

LearnerBuilder fill(const LearnerKindInfo& info) {
  return [&info](const Params& p, DemonDecl& d) {
    d.learner = info.kind;
    d.alpha = p.number("alpha");
    d.alpha_w = p.number_or("alpha_w", 0);
    d.alpha_u = p.number_or("alpha_u", 0);
    d.step_sizes_per_feature = p.boolean("per_feature");
    d.trace = read_trace(p, "trace_");
    if (p.has("initial_weights")) d.initial_weights = p.numbers("initial_weights");
    d.initial_value = p.number_or("initial_value", 0);
    if (info.actor) {
      d.actor_trace = read_trace(p, "actor_trace_");
      const std::string decay = p.text("actor_decay");
      d.actor_decay = decay == "gamma_lambda_next" ? ActorTraceDecay::gamma_lambda_next
                      : decay == "lambda"          ? ActorTraceDecay::lambda_only
                                                   : ActorTraceDecay::gamma_lambda;
    }
  };
}

LearnerTable make_table() {
  LearnerTable t("learner");
  for (const LearnerKindInfo& k : learner_kinds()) t.add({k.name, k.doc, k.params, fill(k)});
  return t;
}

}  // namespace

const std::vector<LearnerKindInfo>& learner_kinds() {
  static const std::vector<LearnerKindInfo> kinds = make_kinds();
  return kinds;
}

const LearnerKindInfo& learner_kind(LearnerKind kind) { return learner_kinds()[static_cast<std::size_t>(kind)]; }

const char* learner_kind_name(LearnerKind kind) noexcept {
  const auto i = static_cast<std::size_t>(kind);
  return i < learner_kinds().size() ? learner_kinds()[i].name : "?";
}

const LearnerTable& learner_types() {
  static const LearnerTable table = make_table();
  return table;
}

}  // namespace horde
