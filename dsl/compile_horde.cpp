#include "dsl/compile_horde.h"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "answers/answer_functions.h"
#include "core/horde/builders.h"
#include "core/horde/horde.h"
#include "core/horde/learner_kinds.h"
#include "dsl/canonical_yaml.h"
#include "dsl/lua/lua_function.h"
#include "dsl/lua/lua_signal_function.h"
#include "dsl/lua/lua_state.h"
#include "dsl/standard_registries.h"
#include "questions/question_functions.h"

namespace horde {
namespace {

// A validated parameter value as core's plain data.
ParamValue param_value(const Spec& s) {
  switch (s.kind()) {
    case Spec::Kind::boolean: return s.as_bool();
    case Spec::Kind::integer: return s.as_int();
    case Spec::Kind::real: return s.as_number();
    case Spec::Kind::string: return s.as_string();
    case Spec::Kind::list: {
      const auto& items = s.items();
      bool numbers = true, strings = true;
      for (const auto& item : items) {
        numbers = numbers && item.is_number();
        strings = strings && item.is_string();
      }
      if (!items.empty() && items.front().is_map()) {
        std::vector<Params> records;
        for (const auto& item : items) {
          Params p;
          for (const auto& e : item.entries()) p.set(e.key, param_value(e.value));
          records.push_back(std::move(p));
        }
        return records;
      }
      if (strings && !items.empty()) {
        std::vector<std::string> out;
        for (const auto& item : items) out.push_back(item.as_string());
        return out;
      }
      std::vector<double> out;
      if (numbers)
        for (const auto& item : items) out.push_back(item.as_number());
      return out;
    }
    default: return std::string(s.describe());
  }
}

// Sets the entries of `map` into p; a nested map's entries as "key.inner" (record parameters).
void set_params(Params& p, const Spec& map, const std::string& prefix) {
  for (const auto& e : map.entries()) {
    if (prefix.empty() && e.key == "type") continue;
    if (e.value.is_map()) set_params(p, e.value, prefix + e.key + ".");
    else p.set(prefix + e.key, param_value(e.value));
  }
}

// The parameters of a `{type: ..., ...}` map (every key but `type`).
Params params_of(const Spec& map) {
  Params p;
  set_params(p, map, "");
  return p;
}

// The registered defaults of `specs` that p lacks (records: their fields', as "name.field").
void fill_defaults(Params& p, const std::vector<ParamSpec>& specs, const std::string& prefix) {
  for (const auto& spec : specs) {
    if (spec.type == ParamSpec::Type::record) fill_defaults(p, spec.fields, prefix + spec.name + ".");
    else if (!p.has(prefix + spec.name) && spec.fallback) p.set(prefix + spec.name, *spec.fallback);
  }
}

// The same, with the registered defaults of parameters the map leaves out (a spec that has
// not been validated yet, e.g. when the environment's signal names are needed for validation).
Params params_of(const Spec& map, const std::vector<ParamSpec>& specs) {
  Params p = params_of(map);
  fill_defaults(p, specs, "");
  return p;
}

std::string type_of(const Spec& map) {
  const Spec* t = map.find("type");
  return t && t->is_string() ? t->as_string() : std::string();
}

class Compiler {
 public:
  Compiler(const Spec& config, std::shared_ptr<LuaState> lua, Diagnostics& diagnostics)
      : config_(config), lua_(std::move(lua)), diagnostics_(diagnostics) {}

  CompiledHorde run() {
    CompiledHorde out;
    const Spec* env_spec = config_.find("environment");
    out.environment = build_environment(*env_spec, KeyPath().key("environment"), diagnostics_);
    if (!out.environment) return out;
    env_signals_ = &out.environment->signals();
    for (const auto& n : out.environment->signals().names()) add_name(n);
    add_name("reward");
    add_name("discount");
    first_derived_ = names_.size();
    if (const Spec* run = config_.find("run")) out.run = read_run_settings(*run);
    const Spec* demons = config_.find("demons");
    if (!demons || !demons->is_list() || demons->items().empty()) {
      out.no_demons = true;
      if (!out.environment->plays_without_demons())
        diagnostics_.error(demons ? demons->location() : config_.location(), KeyPath().key("demons"),
                           "no demons declared: at least one is needed (its behaviour policy chooses the actions)");
      return out;
    }
    declare_signals();
    declare_features();
    declare_policies();
    declare_demons();
    if (diagnostics_.has_errors()) return out;
    bind_lua(out);
    try {
      out.model = std::make_unique<HordeModel>(std::move(blueprint_), out.environment->signals(),
                                               out.environment->num_actions());
    } catch (const ModelErrors& errors) {
      for (const auto& e : errors.errors()) report_model_error(e);
      return out;
    }
    if (!check_rupee_memory(out)) {
      out.model.reset();
      return out;
    }
    out.lua = lua_;
    out.derived_signals = names_.size() - first_derived_;
    return out;
  }

 private:
  // RUPEE (run.log.metrics: rupee) keeps two weight-sized vectors per demon: refuse what would not fit.
  bool check_rupee_memory(const CompiledHorde& out) {
    const auto& m = out.run.metrics;
    if (std::find(m.begin(), m.end(), "rupee") == m.end()) return true;
    const std::size_t bytes = Horde::rupee_bytes(*out.model);
    if (bytes <= Horde::kRupeeMemoryLimit) return true;
    const KeyPath path = KeyPath().key("run").key("log").key("metrics");
    const Spec* node = config_.at(path);
    diagnostics_.error((node ? node : &config_)->location(), path,
                       "rupee for " + std::to_string(out.model->demons().size()) + " demons needs " +
                           std::to_string(bytes >> 20) + " MiB (two vectors of the weight size per demon), more than " +
                           std::to_string(Horde::kRupeeMemoryLimit >> 20) + " MiB: leave rupee out of run.log.metrics");
    return false;
  }

  void add_name(const std::string& n) {
    index_.emplace(n, static_cast<Index>(names_.size()));
    names_.push_back(n);
  }

  SignalLookup lookup() const {
    return [this](const std::string& name) -> Index {
      auto it = index_.find(name);
      if (it == index_.end()) throw std::invalid_argument("unknown signal '" + name + "'");
      return it->second;
    };
  }

  // A derived signal for `decl`, named `name` (already unique).
  void add_signal(SignalDecl decl) {
    add_name(decl.name);
    blueprint_.signals.push_back(std::move(decl));
  }

  // The signal a function slot reads: constants, names, built-ins and Lua functions. Equal
  // slots (same canonical text, or the same Lua identity) share one signal.
  std::string slot_signal(const Spec& slot, const KeyPath& path, const SignalFunctionTable& table,
                          const std::string& preferred_name = "") {
    if (slot.is_string()) return canonical(signal_alias_, slot.as_string());
    // Built with append: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string&&.
    std::string key = slot.is_number() ? "#" : slot.is_function() ? "lua:" : "fn:";
    key.append(slot.is_function() ? slot.as_function()->identity : print_flow(slot));
    if (auto it = shared_.find(key); it != shared_.end()) {
      // A declared signal equal to an earlier one is a second name of the same signal.
      if (!preferred_name.empty() && preferred_name != it->second && !index_.count(preferred_name)) {
        signal_alias_[preferred_name] = it->second;
        if (auto slot_index = index_.find(it->second); slot_index != index_.end()) index_[preferred_name] = slot_index->second;
      }
      return it->second;
    }
    std::string name = preferred_name.empty() ? (slot.is_number() ? key : path.str()) : preferred_name;
    if (index_.count(name)) name = key;  // e.g. two demons' slots happen to share a path
    shared_[key] = name;
    if (slot.is_number()) {
      add_signal({name, slot.as_number(), nullptr});
    } else if (slot.is_function()) {
      lua_signals_.emplace_back(blueprint_.signals.size(), slot.as_function());
      add_signal({name, std::nullopt, nullptr});  // the function is bound once every name is known
    } else {
      const std::string type = type_of(slot);
      const auto* entry = table.find(type);
      if (!entry) {
        diagnostics_.error(slot.location(), path, "unknown " + table.what() + " type '" + type + "'")
            .suggest(type, table.names());
        return name;
      }
      try {
        add_signal({name, std::nullopt, entry->build(params_of(slot), lookup())});
      } catch (const std::exception& e) {
        diagnostics_.error(slot.location(), path, e.what());
      }
    }
    return name;
  }

  void declare_signals() {
    const Spec* signals = config_.find("signals");
    if (!signals) return;
    for (const auto& e : signals->entries())
      slot_signal(e.value, KeyPath().key("signals").key(e.key), question_functions(), e.key);
  }

  std::string add_feature(const std::string& name, const Spec& spec, const KeyPath& path) {
    const std::string key = print_flow(spec);
    if (auto it = shared_features_.find(key); it != shared_features_.end()) {
      if (name != it->second) feature_alias_[name] = it->second;  // a second name of the same map
      return it->second;
    }
    const std::string type = type_of(spec);
    const auto* entry = feature_map_types().find(type);
    if (!entry) {
      diagnostics_.error(spec.location(), path, "unknown feature map type '" + type + "'")
          .suggest(type, feature_map_types().names());
      return name;
    }
    try {
      Params params = params_of(spec);
      if (type == "tile_coder") params = with_signal_ranges(std::move(params));
      blueprint_.features.push_back({name, entry->build(params, lookup(), names_.size())});
      shared_features_[key] = name;
    } catch (const std::exception& e) {
      KeyPath where = path;
      const Spec* value = parameter_named_in(e.what(), spec, where);
      diagnostics_.error(value ? value->location() : spec.location(), where, e.what());
    }
    return name;
  }

  // The value a builder's message "Kind: name = value: expected ..." names (name such as
  // "variables[1].max" or "tilings"), found in `spec` by the longest suffix of that name that
  // is a path there, else by a key of that name that occurs once: so that the error points
  // where the value came from (the including file, an override), not at the section. Null
  // (and `path` unchanged) when it names nothing there.
  static const Spec* parameter_named_in(const std::string& message, const Spec& spec, KeyPath& path) {
    const std::size_t colon = message.find(": "), equals = message.find(" = ");
    if (colon == std::string::npos || equals == std::string::npos || equals < colon) return nullptr;
    std::vector<std::pair<std::string, long>> parts;  // key, or "" with an index
    const std::string name = message.substr(colon + 2, equals - colon - 2);
    for (std::size_t start = 0; start <= name.size();) {
      std::size_t end = name.find_first_of(".[", start);
      if (end == std::string::npos) end = name.size();
      if (end > start) parts.emplace_back(name.substr(start, end - start), -1);
      if (end < name.size() && name[end] == '[') {
        const std::size_t close = name.find(']', end);
        if (close == std::string::npos) return nullptr;
        try {
          parts.emplace_back("", std::stol(name.substr(end + 1, close - end - 1)));
        } catch (const std::exception&) {
          return nullptr;
        }
        start = close + 1;
        if (start < name.size() && name[start] == '.') ++start;
      } else {
        start = end + 1;
      }
    }
    for (std::size_t first = 0; first < parts.size(); ++first) {
      const Spec* at = &spec;
      KeyPath walked = path;
      for (std::size_t k = first; at && k < parts.size(); ++k) {
        const auto& [key, index] = parts[k];
        if (index < 0) {
          at = at->is_map() ? at->find(key) : nullptr;
          walked = walked.key(key);
        } else {
          at = at->is_list() && static_cast<std::size_t>(index) < at->items().size()
                   ? &at->items()[static_cast<std::size_t>(index)]
                   : nullptr;
          walked = walked.index(static_cast<std::size_t>(index));
        }
      }
      if (at && first < parts.size() && (parts[first].second < 0 || first > 0)) {
        path = walked;
        return at;
      }
    }
    return nullptr;
  }

  // A tile coder's variables with the ranges they leave out taken from the environment's
  // declaration, and its `signals` appended as variables (throws naming a signal without one).
  Params with_signal_ranges(Params p) const {
    std::vector<Params> variables = p.has("variables") ? p.records("variables") : std::vector<Params>{};
    auto declared = [&](const std::string& signal) -> SignalRange {
      const auto slot = env_signals_->find(signal);
      const auto range = slot ? env_signals_->range(*slot) : std::nullopt;
      if (!range)
        throw std::invalid_argument("signal '" + signal + "' has no declared range: give its min and max" +
                                    (slot ? "" : " (it is not an environment signal)"));
      return *range;
    };
    for (Params& v : variables) {
      if (v.has("min") && v.has("max")) continue;
      const SignalRange r = declared(v.text("signal"));
      if (!v.has("min")) v.set("min", r.min);
      if (!v.has("max")) v.set("max", r.max);
    }
    if (p.has("signals"))
      for (const std::string& signal : p.names("signals")) {
        const SignalRange r = declared(signal);
        Params v;
        v.set("signal", signal);
        v.set("min", r.min);
        v.set("max", r.max);
        v.set("resolution", p.integer("resolution"));
        v.set("wrap", false);
        variables.push_back(std::move(v));
      }
    p.set("variables", std::move(variables));
    return p;
  }

  void declare_features() {
    const Spec* features = config_.find("features");
    if (!features) return;
    for (const auto& e : features->entries()) add_feature(e.key, e.value, KeyPath().key("features").key(e.key));
  }

  std::string add_policy(const std::string& name, const Spec& spec, const KeyPath& path) {
    const std::string key = spec.is_function() ? "lua:" + spec.as_function()->identity : print_flow(spec);
    if (auto it = shared_policies_.find(key); it != shared_policies_.end()) {
      if (name != it->second) policy_alias_[name] = it->second;  // a second name of the same policy
      return it->second;
    }
    shared_policies_[key] = name;
    if (spec.is_function()) {
      PolicyDecl d;
      d.name = name;
      d.kind = PolicyKind::function;
      lua_policies_.emplace_back(blueprint_.policies.size(), spec.as_function());
      blueprint_.policies.push_back(std::move(d));
      return name;
    }
    const std::string type = type_of(spec);
    const auto* entry = policy_types().find(type);
    if (!entry) {
      diagnostics_.error(spec.location(), path, "unknown policy type '" + type + "'").suggest(type, policy_types().names());
      return name;
    }
    PolicyDecl d = entry->build(params_of(spec));
    d.name = name;
    blueprint_.policies.push_back(std::move(d));
    return name;
  }

  void declare_policies() {
    const Spec* policies = config_.find("policies");
    if (!policies) return;
    for (const auto& e : policies->entries()) add_policy(e.key, e.value, KeyPath().key("policies").key(e.key));
  }

  // A policy slot: a declared name, or an inline policy (named by its path).
  std::string policy_ref(const Spec& slot, const KeyPath& path) {
    if (slot.is_string()) return canonical(policy_alias_, slot.as_string());
    return add_policy(path.str(), slot, path);
  }

  std::string feature_ref(const Spec& slot, const KeyPath& path) {
    if (slot.is_string()) return canonical(feature_alias_, slot.as_string());
    return add_feature(path.str(), slot, path);
  }

  void declare_demons() {
    const Spec* demons = config_.find("demons");
    if (!demons) return;
    std::string behaviour;
    std::string behaviour_demon;
    for (const Spec& d : demons->items()) {
      DemonDecl decl;
      decl.name = d.find("name")->as_string();
      decl.origin = d.location().str();
      const KeyPath path = KeyPath().key("demons").key(decl.name);
      const Spec& learner = *d.find("learner");
      const std::string type = type_of(learner);
      const auto* entry = learner_types().find(type);
      if (!entry) {
        diagnostics_.error(learner.location(), path.key("learner"), "unknown learner type '" + type + "'")
            .suggest(type, learner_types().names());
        continue;
      }
      entry->build(params_of(learner), decl);
      const Spec& q = *d.find("question");
      const Spec& a = *d.find("answer");
      const bool own_target = learner_kind(decl.learner).own_target;
      const std::string target = policy_ref(*q.find("target"), path.key("question").key("target"));
      if (!own_target) decl.target = target;
      else check_own_target(decl, target, *q.find("target"), path.key("question").key("target"));
      decl.gamma = slot_signal(*q.find("gamma"), path.key("question").key("gamma"), question_functions());
      decl.reward = slot_signal(*q.find("r"), path.key("question").key("r"), question_functions());
      decl.z = slot_signal(*q.find("z"), path.key("question").key("z"), question_functions());
      decl.interest = slot_signal(*a.find("interest"), path.key("answer").key("interest"), answer_functions());
      decl.lambda = slot_signal(*a.find("lambda"), path.key("answer").key("lambda"), answer_functions());
      decl.features = feature_ref(*a.find("features"), path.key("answer").key("features"));
      const Spec& b = *a.find("behaviour");
      const std::string behaviour_here = policy_ref(b, path.key("answer").key("behaviour"));
      if (behaviour.empty()) {
        behaviour = behaviour_here;
        behaviour_demon = decl.name;
      } else if (behaviour_here != behaviour) {
        diagnostics_.error(b.location(), path.key("answer").key("behaviour"),
                           "behaviour '" + behaviour_here + "' differs from '" + behaviour + "' of demon '" +
                               behaviour_demon +
                               "': all demons learn from one stream of experience, chosen by one behaviour policy");
      }
      blueprint_.demons.push_back(std::move(decl));
    }
    blueprint_.behaviour = behaviour;
  }

  // A greedy_gq / off_pac demon learns its own target: the config must say so. `name` is the
  // policy the slot resolved to (an inline policy equal to a declared one shares its name).
  void check_own_target(const DemonDecl& decl, const std::string& name, const Spec& slot, const KeyPath& path) {
    const PolicyDecl* p = nullptr;
    for (const auto& q : blueprint_.policies)
      if (q.name == name) p = &q;
    if (p && !p->demon.empty() && p->demon != decl.name && !declares_demon(p->demon)) {
      // A typo in the policy's demon: say so there, not "write what you wrote".
      const Spec* declared = config_.at(KeyPath().key("policies").key(name));
      const Spec* demon = declared ? declared->find("demon") : slot.is_map() ? slot.find("demon") : nullptr;
      const KeyPath demon_path = declared ? KeyPath().key("policies").key(name).key("demon") : path.key("demon");
      diagnostics_.error(demon ? demon->location() : slot.location(), demon_path, "unknown demon '" + p->demon + "'")
          .suggest(p->demon, demon_names());
      return;
    }
    const bool greedy = !learner_kind(decl.learner).actor;  // a value controller's target is greedy, an actor's Gibbs
    const bool ok = p && p->demon == decl.name &&
                    (greedy ? p->kind == PolicyKind::greedy
                            : (p->kind == PolicyKind::gibbs || p->kind == PolicyKind::perturbed_gibbs));
    if (!ok)
      diagnostics_.error(slot.location(), path,
                         std::string("a ") + learner_kind_name(decl.learner) +
                             " demon learns its own target policy: write {type: " + (greedy ? "greedy" : "gibbs") +
                             ", demon: " + decl.name + "}");
  }

  // Whether the config declares a demon named `name`.
  bool declares_demon(const std::string& name) const {
    const std::vector<std::string> names = demon_names();
    return std::find(names.begin(), names.end(), name) != names.end();
  }

  // The names of the config's demons, in order.
  std::vector<std::string> demon_names() const {
    std::vector<std::string> names;
    if (const Spec* demons = config_.find("demons"); demons && demons->is_list())
      for (const Spec& d : demons->items())
        if (const Spec* n = d.find("name"); n && n->is_string()) names.push_back(n->as_string());
    return names;
  }

  void bind_lua(CompiledHorde& out) {
    if (lua_signals_.empty() && lua_policies_.empty()) return;
    auto view = std::make_shared<LuaSignalView>(lua_, names_);
    for (auto& [k, f] : lua_signals_)
      blueprint_.signals[k].function =
          std::make_shared<LuaSignalFunction>(f, view, "signal " + blueprint_.signals[k].name);
    for (auto& [k, f] : lua_policies_)
      blueprint_.policies[k].function =
          std::make_shared<LuaPolicyFunction>(f, view, "policy " + blueprint_.policies[k].name);
    out.view = view;
  }

  void report_model_error(const ModelError& e) {
    KeyPath path;
    const Spec* node = &config_;
    if (e.item.rfind("demon '", 0) == 0) {
      path = KeyPath().key("demons").key(e.name);
    } else if (e.item.rfind("policy '", 0) == 0) {
      path = KeyPath().key("policies").key(e.name);
    } else if (e.item.rfind("feature map '", 0) == 0) {
      path = KeyPath().key("features").key(e.name);
    }
    if (!e.field.empty() && e.field != "name") {
      std::string err;
      if (auto field = KeyPath::parse(e.field, &err))
        for (const auto& s : field->segments()) path = path.key(s.key);
    }
    for (KeyPath p = path; !p.empty(); p = p.parent())
      if (const Spec* found = config_.at(p)) {
        node = found;
        break;
      }
    diagnostics_.error(node->location(), path, e.message);
  }

  const Spec& config_;
  std::shared_ptr<LuaState> lua_;
  Diagnostics& diagnostics_;
  const SignalTable* env_signals_ = nullptr;  // the environment's signals and their declared ranges
  HordeBlueprint blueprint_;
  std::vector<std::string> names_;
  std::map<std::string, Index> index_;
  std::size_t first_derived_ = 0;
  std::map<std::string, std::string> shared_, shared_features_, shared_policies_;
  // Second names of signals, feature maps and policies declared equal to earlier ones: each
  // name works, and they share the one computation (alias -> the first name).
  std::map<std::string, std::string> signal_alias_, feature_alias_, policy_alias_;
  static const std::string& canonical(const std::map<std::string, std::string>& aliases, const std::string& name) {
    const auto it = aliases.find(name);
    return it == aliases.end() ? name : it->second;
  }
  std::vector<std::pair<std::size_t, std::shared_ptr<const LuaFunction>>> lua_signals_, lua_policies_;
};

}  // namespace

std::unique_ptr<Environment> build_environment(const Spec& environment, const KeyPath& path, Diagnostics& diagnostics) {
  const std::string type = type_of(environment);
  const auto* entry = environment_types().find(type);
  if (!entry) {
    diagnostics.error(environment.location(), path, "unknown environment type '" + type + "'")
        .suggest(type, environment_types().names());
    return nullptr;
  }
  try {
    return entry->build(params_of(environment, entry->params));
  } catch (const std::exception& e) {
    diagnostics.error(environment.location(), path, e.what());
    return nullptr;
  }
}

RunSettings read_run_settings(const Spec& run) {
  RunSettings s;
  auto integer = [&](const Spec* node, const char* key, std::uint64_t fallback) {
    const Spec* v = node ? node->find(key) : nullptr;
    return v && v->is_int() ? static_cast<std::uint64_t>(v->as_int()) : fallback;
  };
  s.steps = integer(&run, "steps", s.steps);
  s.episodes = integer(&run, "episodes", s.episodes);
  s.seed = integer(&run, "seed", s.seed);
  s.threads = static_cast<std::size_t>(integer(&run, "threads", s.threads));
  const Spec* log = run.find("log");
  s.log_interval = integer(log, "interval", s.log_interval);
  s.checkpoint_every = integer(&run, "checkpoint_every", s.checkpoint_every);
  s.bin_games = integer(&run, "bin_games", s.bin_games);
  if (const Spec* v = run.find("plot"); v && v->is_bool()) s.plot = v->as_bool();
  if (const Spec* v = run.find("compare_with"); v && v->is_string()) s.compare_with = v->as_string();
  if (const Spec* means = log ? log->find("means") : nullptr; means && means->is_bool()) s.log_means = means->as_bool();
  if (const Spec* metrics = log ? log->find("metrics") : nullptr; metrics && metrics->is_list())
    for (const auto& m : metrics->items()) s.metrics.push_back(m.as_string());
  if (const Spec* record = run.find("record")) {
    if (const Spec* f = record->find("folder"); f && f->is_string()) s.runs_folder = f->as_string();
    if (const Spec* t = record->find("trajectory"); t && t->is_bool()) s.record_trajectory = t->as_bool();
    if (const Spec* h = record->find("heartbeat"); h && h->is_number()) s.heartbeat_seconds = h->as_number();
  }
  return s;
}

CompiledHorde compile_horde(const Spec& config, std::shared_ptr<LuaState> lua, Diagnostics& diagnostics) {
  return Compiler(config, std::move(lua), diagnostics).run();
}

}  // namespace horde
