// YAML → spec, with yaml-cpp: every node gets its file:line:col (from YAML::Mark), plain
// scalars are typed by the YAML 1.2 core schema (quoted scalars stay strings), duplicate
// keys and syntax errors are reported at their position.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "dsl/config_limits.h"
#include "dsl/diagnostics.h"
#include "dsl/spec.h"

namespace horde {

// Reads and parses a YAML file; nullopt (with errors reported) when unreadable or malformed.
// An empty file is an empty map. A file beyond `limits` is a located error.
std::optional<Spec> load_yaml_file(const std::string& path, Diagnostics& diagnostics, const ConfigLimits& limits = {});

// Parses YAML text; `file` is the name used in locations.
std::optional<Spec> load_yaml_text(std::string_view text, const std::string& file, Diagnostics& diagnostics,
                                   const ConfigLimits& limits = {});

// Parses a command-line override value (`0.4`, `[1, 2]`, `{a: 1}`, `hello`): every node is
// located at `where`. An empty text is the empty string (as in Hydra).
std::optional<Spec> parse_yaml_value(std::string_view text, const SourceLocation& where, Diagnostics& diagnostics);

}  // namespace horde
