#include "apps/horde/load_horde.h"

#include <filesystem>

#include "apps/horde/interrupt.h"
#include "apps/horde/memory_estimate.h"
#include "dsl/standard_registries.h"
#include "soccer/soccer_roles.h"

namespace horde {

namespace {

// The standard registries plus the environment's signal names, so that signal references are checked.
LoadOptions horde_load_options() {
  soccer::register_soccer_environments();  // the app's environments beside core's
  LoadOptions options;
  options.registries = standard_registries();
  options.lua_limits.interrupt = &interrupted;  // Ctrl-C stops Lua too, in a load or in a step
  options.registries.environment_signals = [](const Spec& environment) -> std::optional<std::vector<std::string>> {
    Diagnostics ignored;  // a bad environment is reported by validation and compilation
    auto env = build_environment(environment, KeyPath(), ignored);
    if (!env) return std::nullopt;
    std::vector<std::string> names = env->signals().names();
    names.push_back("reward");
    names.push_back("discount");
    return names;
  };
  return options;
}

LoadedHorde compiled_if_asked(LoadedConfig config, bool compile) {
  LoadedHorde out{std::move(config), {}};
  if (compile && out.config.ok()) out.compiled = compile_horde(out.config.spec, out.config.lua, out.config.diagnostics);
  if (out.compiled.model && out.config.ok()) {
    // Refused here, before a run folder or a weight exists: check and run agree.
    const auto* soccer = dynamic_cast<const soccer::SoccerRolesEnvironment*>(out.compiled.environment.get());
    const int hordes = soccer && soccer->config().learning() ? soccer->config().team_size - 1 : 1;
    require_memory_fits(*out.compiled.model, hordes, out.config.spec, out.config.diagnostics);
  }
  return out;
}

}  // namespace

LoadedHorde load_horde(const std::string& path, const std::vector<std::string>& overrides, bool compile) {
  return compiled_if_asked(load_config(path, overrides, horde_load_options()), compile);
}

LoadedHorde load_horde_text(std::string_view text, const std::string& path, const std::vector<std::string>& overrides,
                            bool compile) {
  return compiled_if_asked(load_config_text(text, path, overrides, horde_load_options()), compile);
}

std::string config_name(const std::string& path) { return std::filesystem::path(path).stem().string(); }

}  // namespace horde
