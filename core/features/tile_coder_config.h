// Plain-data description of a hashed tile coder, so that the DSL can build one from YAML
// field by field and print it back. validate() checks it; TileCoder's constructor calls it.
#pragma once

#include <cstdint>
#include <vector>

#include "core/real.h"

namespace horde {

// One input variable inside a tiling group.
struct TileVariable {
  Index input = 0;              // position of the variable in the input array given to encode()
  double min = 0;               // lower end of the tiled range
  double max = 1;               // upper end of the tiled range; must be > min
  std::uint32_t resolution = 1; // tiles across [min, max]: tile width w = (max - min) / resolution
  bool wrap = false;            // periodic (angles): x and x + (max - min) share tiles; no clamping
};

// Variables tiled jointly by `tilings` offset grids (one variable: the paper's layout).
struct TileGroup {
  std::vector<TileVariable> variables;  // 1..kMaxGroupVariables variables tiled together
  std::uint32_t tilings = 16;           // grids per group; a power of two (1, 2, 4, ..., 65536)
};

// A whole tile coder: its groups, the hashed memory and the bias feature.
struct TileCoderConfig {
  std::vector<TileGroup> groups;     // at least one group
  Index input_count = 0;             // length of the input array; every TileVariable::input < this
  Index memory = 1000001;            // feature indices are in [0, memory); the paper uses 10^6 + 1
  bool bias = true;                  // one always-on feature (value 1) at index memory - 1
  bool count_collisions = false;     // keep a 64-bit key per slot (8 bytes x memory) to count collisions
};

constexpr std::size_t kMaxGroupVariables = 32;   // joint tiling beyond this is never what one wants
constexpr std::uint32_t kMaxTilings = 65536;     // tiling numbers are packed into 16 bits of the key
constexpr std::uint32_t kMaxResolution = 1u << 24;  // keeps every tile coordinate within 32 bits
constexpr std::size_t kMaxGroups = 65536;        // group numbers are packed into 16 bits of the key

// Throws InvalidParameter naming the first bad field, e.g. "TileCoder: groups[0].tilings = 12: ...".
void validate(const TileCoderConfig& config);

// Number of features encode() sets: the sum of the groups' tilings, plus one for the bias.
std::size_t active_count(const TileCoderConfig& config) noexcept;

}  // namespace horde
