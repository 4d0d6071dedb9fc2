#include "core/features/tile_coder_config.h"

#include <cmath>
#include <sstream>
#include <string>

#include "core/check.h"

namespace horde {
namespace {

constexpr const char* kWhere = "TileCoder";

// Throws InvalidParameter in check.h's format: "TileCoder: <name> = <value>: expected <expected>".
template <class Value>
[[noreturn]] void fail(const std::string& name, const Value& value, const std::string& expected) {
  std::ostringstream msg;
  msg << kWhere << ": " << name << " = " << value << ": expected " << expected;
  throw InvalidParameter(msg.str());
}

bool is_power_of_two(std::uint32_t n) noexcept { return n != 0 && (n & (n - 1)) == 0; }

void validate_variable(const TileVariable& v, const std::string& name, Index input_count) {
  if (v.input >= input_count)
    fail(name + ".input", v.input, "an index < input_count = " + std::to_string(input_count));
  if (!std::isfinite(v.min)) fail(name + ".min", v.min, "a finite value");
  if (!std::isfinite(v.max)) fail(name + ".max", v.max, "a finite value");
  if (!(v.max > v.min)) {
    std::ostringstream expected;
    expected << "a value > min = " << v.min;
    fail(name + ".max", v.max, expected.str());
  }
  if (!std::isfinite(v.max - v.min)) fail(name + ".max - min", v.max - v.min, "a finite width");
  if (v.resolution < 1 || v.resolution > kMaxResolution)
    fail(name + ".resolution", v.resolution, "an integer in [1, " + std::to_string(kMaxResolution) + "] (tiles across [min, max])");
}

void validate_group(const TileGroup& group, const std::string& name, Index input_count) {
  if (group.variables.empty()) fail(name + ".variables.size()", 0, "at least one variable");
  if (group.variables.size() > kMaxGroupVariables)
    fail(name + ".variables.size()", group.variables.size(),
         "at most " + std::to_string(kMaxGroupVariables) + " variables tiled jointly");
  if (group.tilings < 1) fail(name + ".tilings", group.tilings, "an integer >= 1");
  if (!is_power_of_two(group.tilings) || group.tilings > kMaxTilings)
    fail(name + ".tilings", group.tilings,
         "a power of two (1, 2, 4, 8, 16, ..., " + std::to_string(kMaxTilings) +
             ") so that the tilings' odd displacements are all distinct");
  for (std::size_t d = 0; d < group.variables.size(); ++d)
    validate_variable(group.variables[d], name + ".variables[" + std::to_string(d) + "]", input_count);
}

}  // namespace

std::size_t active_count(const TileCoderConfig& config) noexcept {
  std::size_t count = config.bias ? 1 : 0;
  for (const TileGroup& group : config.groups) count += group.tilings;
  return count;
}

void validate(const TileCoderConfig& config) {
  if (config.groups.empty()) fail("groups.size()", 0, "at least one tiling group");
  if (config.groups.size() > kMaxGroups)
    fail("groups.size()", config.groups.size(), "at most " + std::to_string(kMaxGroups) + " groups");
  if (config.input_count < 1) fail("input_count", config.input_count, "an integer >= 1 (length of the input array)");
  for (std::size_t g = 0; g < config.groups.size(); ++g)
    validate_group(config.groups[g], "groups[" + std::to_string(g) + "]", config.input_count);
  const std::size_t needed = active_count(config);
  if (config.memory < needed) {
    const std::size_t tiles = needed - (config.bias ? 1 : 0);
    fail("memory", config.memory,
         "at least " + std::to_string(needed) + " = active features (" + std::to_string(tiles) + " tiles" +
             (config.bias ? " + 1 bias)" : ")"));
  }
}

}  // namespace horde
