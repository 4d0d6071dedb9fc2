#include "dsl/horde_schema.h"

namespace horde {
namespace {

Spec strings(std::initializer_list<const char*> words) {
  Spec::List items;
  for (const char* word : words) items.push_back(Spec::string(word));
  return Spec::list(std::move(items));
}

// Step sizes and trace parameters belong to each learner type (core's learner table:
// alpha, alpha_w, alpha_u, per_feature, trace_cap, trace_threshold, trace_kind, ...).
Schema learner_schema(const Registries& registries) { return Schema::typed(registries.learners, "learner"); }

Schema question_schema(const Registries& registries, const SlotServices* services) {
  const Range unit{0.0, 1.0};
  return Schema::record({
      required("target", policy_slot(registries.policies, services), "target policy π"),
      required("gamma", scalar_function_slot("continuation", registries.continuations, unit, services),
               "continuation γ(s) in [0, 1] (1 - termination probability)"),
      required("r", scalar_function_slot("cumulant", registries.cumulants, std::nullopt, services),
               "transient cumulant r(s')"),
      defaulted("z", scalar_function_slot("cumulant", registries.cumulants, std::nullopt, services), Spec::real(0.0),
                "terminal cumulant z(s'), paid on termination"),
  });
}

Schema answer_schema(const Registries& registries, const SlotServices* services) {
  const Range unit{0.0, 1.0};
  return Schema::record({
      required("behaviour", policy_slot(registries.policies, services), "behaviour policy π_b"),
      defaulted("interest", scalar_function_slot("interest", registries.interests, unit, services), Spec::real(1.0),
                "interest I(s, a) in [0, 1]"),
      required("features", feature_slot(registries.features), "feature map φ"),
      defaulted("lambda", scalar_function_slot("trace decay", registries.trace_decays, unit, services),
                Spec::real(0.0), "trace decay λ(s) in [0, 1]"),
  });
}

Schema demon_schema(const Registries& registries, const SlotServices* services) {
  return Schema::record({
      required("name", Schema::string(), "unique name; demons.NAME addresses it in overrides"),
      required("learner", learner_schema(registries), "learner type and step sizes"),
      required("question", question_schema(registries, services), "question (π, γ, r, z)"),
      required("answer", answer_schema(registries, services), "answer (π_b, I, φ, λ)"),
  });
}

Schema run_schema() {
  Schema log = Schema::record({
      defaulted("interval", Schema::integer().at_least(1), Spec::integer(1000), "steps between two log lines"),
      defaulted("metrics", Schema::list(Schema::string().one_of({"prediction", "td_error", "rupee", "ude"})),
                strings({"prediction", "td_error", "ude"}),
                "per-demon metrics to log (rupee is opt-in: two weight-sized vectors per demon)"),
      defaulted("means", Schema::boolean(), Spec::boolean(false),
                "also log each metric's mean over the steps since the last log line (<metric>_mean; not soccer_roles)"),
  });
  Schema record = Schema::record({
      defaulted("folder", Schema::string(), Spec::string("runs"), "folder that holds the run folders"),
      defaulted("trajectory", Schema::boolean(), Spec::boolean(false), "also record every step's observation"),
      defaulted("heartbeat", Schema::number().at_least(0), Spec::real(10),
                "seconds between two rewrites of status.json while the run goes on (a killed run shows a stale one)"),
  });
  Schema run = Schema::record({
      defaulted("steps", Schema::integer().at_least(0), Spec::integer(100000), "step limit (0: none)"),
      defaulted("episodes", Schema::integer().at_least(0), Spec::integer(0), "episode limit (0: none)"),
      defaulted("seed", Schema::integer().at_least(0), Spec::integer(0), "the run seed; every stream derives from it"),
      defaulted("threads", Schema::integer().at_least(1), Spec::integer(1), "learning threads (results do not depend on it)"),
      defaulted("log", log, Spec::map(), "logging"),
      defaulted("record", record, Spec::map(), "what the run folder keeps"),
      defaulted("checkpoint_every", Schema::integer().at_least(0), Spec::integer(0),
                "steps between two checkpoints that `horde run --resume` continues from (0: none; soccer: games)"),
      defaulted("compare_with", Schema::string().one_of({"none", "hand_tuned", "static", "scram"}), Spec::string("none"),
                "soccer_roles: also play this strategy on the same game seeds and report it beside ours"),
      defaulted("bin_games", Schema::integer().at_least(1), Spec::integer(20),
                "soccer_roles: games per bin of the summary's learning curve"),
      defaulted("plot", Schema::boolean(), Spec::boolean(false),
                "write learning_curve.png into the run folder at the end (gnuplot; as `horde plot`)"),
  });
  return run.then([](Spec& value, const KeyPath& path, ValidationContext& context) {
    if (value.find("steps")->as_int() == 0 && value.find("episodes")->as_int() == 0) {
      context.diagnostics.error(value.location(), path, "steps and episodes are both 0: the run would never stop");
    }
  });
}

}  // namespace

Schema horde_config_schema(const Registries& registries, const SlotServices* services) {
  return Schema::record({
      required("environment", Schema::typed(registries.environments, "environment"), "the environment and its parameters"),
      defaulted("signals", Schema::dictionary(scalar_function_slot("signal", registries.signals, std::nullopt, services)),
                Spec::map(), "derived signals, by name"),
      defaulted("features", Schema::dictionary(Schema::typed(registries.features, "feature")), Spec::map(),
                "feature maps φ, by name"),
      defaulted("policies", Schema::dictionary(policy_slot(registries.policies, services)), Spec::map(),
                "policies π and π_b, by name"),
      defaulted("demons", Schema::list(demon_schema(registries, services)).keyed_by("name", "demon"), Spec::list(),
                "the demons (none only where the environment plays without them, e.g. a fixed soccer strategy)"),
      defaulted("run", run_schema(), Spec::map(), "the run"),
  });
}

void declare_names(const Spec& root, const Registries& registries, ValidationContext& context) {
  NameScope signals, policies, features;
  if (const Spec* declared = root.find("signals")) signals.names = declared->keys();
  if (const Spec* declared = root.find("policies")) policies.names = declared->keys();
  if (const Spec* declared = root.find("features")) features.names = declared->keys();
  signals.closed = false;
  const Spec* environment = root.find("environment");
  if (environment && registries.environment_signals) {
    if (auto provided = registries.environment_signals(*environment)) {
      signals.names.insert(signals.names.end(), provided->begin(), provided->end());
      signals.closed = true;
    }
  }
  context.scopes["signal"] = std::move(signals);
  context.scopes["policy"] = std::move(policies);
  context.scopes["feature"] = std::move(features);
}

void validate_horde_config(Spec& root, const Registries& registries, const SlotServices& services,
                           Diagnostics& diagnostics) {
  ValidationContext context{diagnostics, {}};
  declare_names(root, registries, context);
  validate(root, horde_config_schema(registries, &services), KeyPath(), context);
}

}  // namespace horde
