// Builds a built-in environment by name with its default options. A stopgap until the DSL's
// registry (which will also take options); the names are the environments' name() values.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/environments/environment.h"

namespace horde {

// The names make_environment accepts, sorted.
std::vector<std::string> environment_names();
// A new environment with default options; throws std::invalid_argument listing the known names.
std::unique_ptr<Environment> make_environment(std::string_view name);

}  // namespace horde
