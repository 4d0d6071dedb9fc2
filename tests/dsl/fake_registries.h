// Small registries for the dsl tests, independent of the real type tables: an environment
// `random_walk` that provides the signals x, reward, ball_dx and goal; a feature map
// `tile_coder`; policies `uniform` and `epsilon_greedy`; learners `td` and `gtd`; scalar
// functions `constant` and `terminate_when`.
#pragma once

#include "dsl/load_config.h"
#include "dsl/registries.h"
#include "dsl/type_registry.h"

namespace horde::testing {

inline const SchemaRegistry& fake_environments() {
  static const SchemaRegistry registry = [] {
    SchemaRegistry r;
    r.add("random_walk", {defaulted("states", Schema::integer().at_least(3), Spec::integer(7))}, "a chain");
    return r;
  }();
  return registry;
}

inline const SchemaRegistry& fake_features() {
  static const SchemaRegistry registry = [] {
    SchemaRegistry r;
    r.add("tile_coder", {defaulted("tilings", Schema::integer().at_least(1), Spec::integer(8)),
                         optional("signals", Schema::list(Schema::string().refers_to("signal")))});
    return r;
  }();
  return registry;
}

inline const SchemaRegistry& fake_policies() {
  static const SchemaRegistry registry = [] {
    SchemaRegistry r;
    r.add("uniform", {});
    r.add("epsilon_greedy", {required("demon", Schema::string()),
                             defaulted("epsilon", Schema::number().in_range(0, 1), Spec::real(0.05))});
    return r;
  }();
  return registry;
}

inline const SchemaRegistry& fake_learners() {
  static const SchemaRegistry registry = [] {
    SchemaRegistry r;
    r.add("td", {required("alpha", Schema::number().above(0))});
    r.add("gtd", {required("alpha", Schema::number().above(0)),
                  defaulted("alpha_w", Schema::number().at_least(0), Spec::real(0.0))});
    return r;
  }();
  return registry;
}

inline const SchemaRegistry& fake_functions() {
  static const SchemaRegistry registry = [] {
    SchemaRegistry r;
    r.add("constant", {required("value", Schema::number())});
    r.add("terminate_when", {required("signal", Schema::string().refers_to("signal"))});
    return r;
  }();
  return registry;
}

// Every slot checked, with the environment's signals known.
inline LoadOptions fake_options() {
  LoadOptions options;
  Registries& r = options.registries;
  r.environments = &fake_environments();
  r.features = &fake_features();
  r.policies = &fake_policies();
  r.learners = &fake_learners();
  r.signals = r.continuations = r.cumulants = r.interests = r.trace_decays = &fake_functions();
  r.environment_signals = [](const Spec& environment) -> std::optional<std::vector<std::string>> {
    const Spec* type = environment.find("type");
    if (type && type->is_string() && type->as_string() == "random_walk") {
      return std::vector<std::string>{"x", "reward", "ball_dx", "goal"};
    }
    return std::nullopt;
  };
  options.lua_limits.instruction_budget = 1'000'000;
  options.lua_limits.memory_cap = std::size_t{16} << 20;
  return options;
}

}  // namespace horde::testing
