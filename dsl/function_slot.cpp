#include "dsl/function_slot.h"

#include <filesystem>

#include "dsl/yaml_scalar.h"

namespace horde {
namespace fs = std::filesystem;
namespace {

constexpr const char* kScalarForms =
    "a number, a signal name, {type: ...}, {lua: \"function(s) ... end\"} or {file: F.lua, function: NAME}";
constexpr const char* kPolicyForms =
    "a policy name, {type: ...}, {lua: \"function(s) ... end\"} or {file: F.lua, function: NAME}";

// Reports keys of `value` other than `allowed`; true when there are none.
bool only_keys(const Spec& value, std::initializer_list<const char*> allowed, const KeyPath& path,
               Diagnostics& diagnostics) {
  bool clean = true;
  std::vector<std::string> names(allowed.begin(), allowed.end());
  for (const Spec::Entry& entry : value.entries()) {
    bool known = false;
    for (const char* key : allowed) known = known || entry.key == key;
    if (known) continue;
    diagnostics.error(entry.key_location, path.key(entry.key), "unknown key '" + entry.key + "' in a Lua function")
        .suggest(entry.key, names);
    clean = false;
  }
  return clean;
}

// Replaces `{lua: ...}` or `{file: ..., function: ...}` by a Lua-function value.
// True when `value` had one of those forms (whether or not it compiled).
bool take_lua_function(Spec& value, const KeyPath& path, const SlotServices* services, Diagnostics& diagnostics) {
  if (value.find("lua_function")) {
    diagnostics.error(value.location(), path,
                      "a Lua function printed from a Lua config cannot be read back; load the Lua config that defines it");
    return true;
  }
  const bool inline_form = value.find("lua") != nullptr;
  const bool file_form = value.find("file") || value.find("function");
  if (!inline_form && !file_form) return false;
  if (!services || !services->lua) {
    diagnostics.error(value.location(), path, "Lua functions are not available here");
    return true;
  }
  if (inline_form) {
    if (!only_keys(value, {"lua"}, path, diagnostics)) return true;
    const Spec& source = *value.find("lua");
    std::optional<std::string> text = source.get_string(path.key("lua"), diagnostics);
    if (!text) return true;
    if (Spec::FunctionPtr function = services->lua->compile_inline(*text, source.location(), path.key("lua"), diagnostics)) {
      value = Spec::function(function, value.location());
    }
    return true;
  }
  if (!only_keys(value, {"file", "function"}, path, diagnostics)) return true;
  const Spec* file = value.find("file");
  const Spec* name = value.find("function");
  if (!file || !name) {
    diagnostics.error(value.location(), path, std::string("a Lua file function needs both 'file:' and 'function:' (missing '") +
                                                  (file ? "function" : "file") + "')");
    return true;
  }
  std::optional<std::string> file_text = file->get_string(path.key("file"), diagnostics);
  std::optional<std::string> name_text = name->get_string(path.key("function"), diagnostics);
  if (!file_text || !name_text) return true;
  // Relative to the file that wrote it; printed relative to the root config's folder.
  const fs::path folder = file->location().in_a_file() ? fs::path(file->location().file).parent_path()
                                                       : fs::path(services->root_folder);
  const std::string resolved = (folder / *file_text).lexically_normal().string();
  const fs::path root = services->root_folder.empty() ? fs::path(".") : fs::path(services->root_folder);
  std::string shown = fs::path(resolved).lexically_relative(root.lexically_normal()).string();
  if (shown.empty()) shown = resolved;
  if (Spec::FunctionPtr function =
          services->lua->file_function(resolved, shown, *name_text, file->location(), path, diagnostics)) {
    value = Spec::function(function, value.location());
  }
  return true;
}

std::string map_keys(const Spec& value) {
  std::string keys;
  for (const Spec::Entry& entry : value.entries()) keys += (keys.empty() ? "" : ", ") + entry.key;
  return keys;
}

}  // namespace

Schema scalar_function_slot(std::string what, const TypeRegistry* builtins, std::optional<Range> constant_range,
                            const SlotServices* services) {
  Schema constant = constant_range ? Schema::number().in_range(constant_range->low, constant_range->high) : Schema::number();
  Schema builtin = Schema::typed(builtins, what);
  return Schema::custom(kScalarForms, [constant, builtin, services](Spec& value, const KeyPath& path,
                                                                    ValidationContext& context) {
    Diagnostics& diagnostics = context.diagnostics;
    switch (value.kind()) {
      case Spec::Kind::integer:
      case Spec::Kind::real: validate(value, constant, path, context); return;
      case Spec::Kind::string: check_reference(value.as_string(), "signal", value.location(), path, context); return;
      case Spec::Kind::function: return;
      case Spec::Kind::map:
        if (take_lua_function(value, path, services, diagnostics)) return;
        if (value.find("type")) {
          validate(value, builtin, path, context);
          return;
        }
        diagnostics.error(value.location(), path,
                          std::string("expected ") + kScalarForms + ", got a map with keys: " + map_keys(value));
        return;
      default:
        diagnostics.error(value.location(), path, std::string("expected ") + kScalarForms + ", got " + value.describe());
    }
  });
}

Schema policy_slot(const TypeRegistry* policies, const SlotServices* services) {
  Schema builtin = Schema::typed(policies, "policy");
  return Schema::custom(kPolicyForms, [builtin, services](Spec& value, const KeyPath& path, ValidationContext& context) {
    Diagnostics& diagnostics = context.diagnostics;
    if (value.is_string()) {
      check_reference(value.as_string(), "policy", value.location(), path, context);
    } else if (value.is_map()) {
      if (take_lua_function(value, path, services, diagnostics)) return;
      validate(value, builtin, path, context);
    } else if (!value.is_function()) {
      diagnostics.error(value.location(), path, std::string("expected ") + kPolicyForms + ", got " + value.describe());
    }
  });
}

Schema feature_slot(const TypeRegistry* features) {
  Schema builtin = Schema::typed(features, "feature");
  return Schema::custom("a feature map name or {type: ...}", [builtin](Spec& value, const KeyPath& path,
                                                                         ValidationContext& context) {
    if (value.is_string()) {
      check_reference(value.as_string(), "feature", value.location(), path, context);
    } else if (value.is_map()) {
      validate(value, builtin, path, context);
    } else {
      context.diagnostics.error(value.location(), path,
                                "expected a feature map name or {type: ...}, got " + value.describe());
    }
  });
}

}  // namespace horde
