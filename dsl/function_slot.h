// Function slots: the places of a config that hold a function of the state (a signal, γ,
// r, z, I, λ) or a policy. A scalar slot accepts
//   a constant              gamma: 0.9            (range-checked: γ, λ, I in [0, 1])
//   a signal name           r: ball_dx            (checked against the declared signals)
//   a built-in function     gamma: {type: terminate_on, signal: goal}   (checked in a registry)
//   an inline Lua function  r: {lua: "function(s) return s.ball_dx - 0.01 end"}
//   a Lua file function     r: {file: rewards.lua, function: progress}
//   a Lua function value    (from a Lua config)
// Validation compiles Lua (reporting syntax errors at the YAML position) and replaces the
// map with a Lua-function value.
#pragma once

#include <optional>
#include <string>

#include "dsl/lua/lua_context.h"
#include "dsl/schema.h"
#include "dsl/type_registry.h"

namespace horde {

// What function slots need from the load that validates them.
struct SlotServices {
  LuaContext* lua = nullptr;  // compiles Lua functions; null: Lua functions are rejected
  std::string root_folder;    // `file:` paths are rewritten relative to this folder
};

// The closed range a constant must lie in.
struct Range {
  double low;
  double high;
};

// A slot holding a function of the state; `what` names the registry's kind in messages
// ("cumulant"), `builtins` checks `{type: ...}` (nullptr: unchecked). `services` must
// outlive validation.
Schema scalar_function_slot(std::string what, const TypeRegistry* builtins, std::optional<Range> constant_range,
                            const SlotServices* services);

// A slot holding a policy: the name of a declared policy, an inline `{type: ...}` policy,
// or a Lua function.
Schema policy_slot(const TypeRegistry* policies, const SlotServices* services);

// A slot holding a feature map: the name of a declared feature map or an inline `{type: ...}`.
Schema feature_slot(const TypeRegistry* features);

}  // namespace horde
