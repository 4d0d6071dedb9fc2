// The learner types a demon's `learner: {type: ...}` may name, with their step sizes and
// trace parameters. Step sizes may be given per active feature (`per_feature: true`), as the
// paper writes them (α = 0.01 / active features): the model divides by φ's active count.
#include "core/horde/builders.h"

namespace horde {
namespace {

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

LearnerBuilder fill(LearnerKind kind) {
  return [kind](const Params& p, DemonDecl& d) {
    d.learner = kind;
    d.alpha = p.number("alpha");
    d.alpha_w = p.number_or("alpha_w", 0);
    d.alpha_u = p.number_or("alpha_u", 0);
    d.step_sizes_per_feature = p.boolean("per_feature");
    d.trace = read_trace(p, "trace_");
    if (p.has("initial_weights")) d.initial_weights = p.numbers("initial_weights");
    d.initial_value = p.number_or("initial_value", 0);
    if (kind == LearnerKind::off_pac) {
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
  const auto trace = trace_params("trace_", "trace");
  t.add({"td", "TD(λ), on-policy state-value prediction (nexting)",
         with({alpha("alpha", "step size α"), per_feature(), initial_weights(), initial_value()}, trace), fill(LearnerKind::td)});
  t.add({"gtd", "GTD(λ), off-policy state-value prediction",
         with({alpha("alpha", "step size α_v of the values"), alpha_w(0), per_feature(), initial_weights(), initial_value()}, trace),
         fill(LearnerKind::gtd)});
  t.add({"emphatic_td", "emphatic TD(λ) (Sutton, Mahmood & White 2016), off-policy prediction with interest",
         with({alpha("alpha", "step size α"), per_feature(), initial_weights(), initial_value()}, trace), fill(LearnerKind::emphatic_td)});
  t.add({"gq", "GQ(λ), off-policy action-value prediction for any target policy",
         with({alpha("alpha", "step size α_θ"), alpha_w(0), per_feature(), initial_weights(), initial_value()}, trace), fill(LearnerKind::gq)});
  t.add({"greedy_gq", "Greedy-GQ(λ), off-policy control (the paper's Algorithm 1)",
         with({alpha("alpha", "step size α_θ"), alpha_w(0), per_feature(), initial_weights(), initial_value()}, trace), fill(LearnerKind::greedy_gq)});
  t.add({"off_pac", "Off-PAC, off-policy actor-critic with a Gibbs actor (the paper's Algorithm 2)",
         with(with({alpha("alpha", "critic step size α_v"), alpha_w(0), alpha("alpha_u", "actor step size α_u"),
                    per_feature(), initial_weights(), initial_value(),
                    text_param("actor_decay", "actor trace decay: γλ (default), γ(S_t)λ(S_t+1) as printed, or λ",
                               {"gamma_lambda", "gamma_lambda_next", "lambda"}, "gamma_lambda")},
                   trace),
              trace_params("actor_trace_", "actor trace")),
         fill(LearnerKind::off_pac)});
  return t;
}

}  // namespace

const LearnerTable& learner_types() {
  static const LearnerTable table = make_table();
  return table;
}

}  // namespace horde
