#include "dsl/load_config.h"

#include <algorithm>
#include <filesystem>

#include "dsl/compose.h"
#include "dsl/horde_schema.h"
#include "dsl/lua/lua_context.h"
#include "dsl/overrides.h"
#include "dsl/templates.h"

namespace horde {

void apply_overrides(Spec& composed, const std::vector<std::string>& overrides, Diagnostics& diagnostics,
                     const Registries* registries) {
  // The tree as validation will see it: templates expanded, defaults filled (without Lua).
  auto exists_after_expansion = [&composed, registries](const KeyPath& path) {
    Spec expanded = composed;
    Diagnostics ignored;
    expand_templates(expanded, ignored);
    if (registries) validate_horde_config(expanded, *registries, SlotServices{}, ignored);
    return expanded.at(path) != nullptr;
  };
  for (std::size_t i = 0; i < overrides.size(); ++i) {
    if (auto change = parse_override(overrides[i], static_cast<int>(i) + 1, diagnostics)) {
      apply_override(composed, *change, diagnostics, exists_after_expansion);
    }
  }
}

namespace {

// The pipeline after reading: compose → overrides → templates → validation.
LoadedConfig load(const std::string& path, std::optional<std::string_view> text,
                  const std::vector<std::string>& overrides, const LoadOptions& options) {
  LoadedConfig loaded;
  LuaContext lua(options.lua_limits);
  Composer composer(lua, loaded.diagnostics, options.config_limits);
  std::optional<Spec> composed = text ? composer.compose_text(*text, path) : composer.compose(path);
  const bool composed_cleanly = composed && !loaded.diagnostics.has_errors();
  if (composed_cleanly) {
    loaded.spec = std::move(*composed);
    apply_overrides(loaded.spec, overrides, loaded.diagnostics, &options.registries);
    expand_templates(loaded.spec, loaded.diagnostics);
    SlotServices services{&lua, std::filesystem::path(path).parent_path().string()};
    validate_horde_config(loaded.spec, options.registries, services, loaded.diagnostics);
  }
  composer.add_include_notes(loaded.diagnostics);

  loaded.files = composer.files();
  for (const std::string& file : lua.files()) {
    if (std::find(loaded.files.begin(), loaded.files.end(), file) == loaded.files.end()) loaded.files.push_back(file);
  }
  if (lua.started()) loaded.lua = lua.state();
  return loaded;
}

}  // namespace

LoadedConfig load_config(const std::string& path, const std::vector<std::string>& overrides,
                         const LoadOptions& options) {
  return load(path, std::nullopt, overrides, options);
}

LoadedConfig load_config_text(std::string_view text, const std::string& path, const std::vector<std::string>& overrides,
                              const LoadOptions& options) {
  return load(path, text, overrides, options);
}

}  // namespace horde
