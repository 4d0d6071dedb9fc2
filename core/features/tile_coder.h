// Hashed tile coding (Sutton & Barto 2nd ed. §9.5.4): real-valued input variables become a
// sparse binary feature vector with a fixed number of active features. Each group of
// variables is covered by `tilings` offset grids; the tile that holds the input in each grid
// is hashed into [0, memory - bias) and set to 1. The paper tiles each of its 18..38 soccer
// variables on its own with 16 tilings, plus a bias, into 10^6 + 1 features.
//
//   TileCoderConfig config;  // plain data; see tile_coder_config.h
//   config.input_count = 2;
//   config.groups = {{.variables = {{.input = 0, .min = -1.2, .max = 0.6, .resolution = 8}}, .tilings = 16}};
//   TileCoder coder(config);
//   SparseVector phi = coder.make_output();
//   coder.encode(inputs, phi);  // phi: 16 tiles + 1 bias, value 1 each
//
// Output order: group by group, tiling 0..n-1 within a group, the bias last (index memory - 1);
// with a bias, tiles are hashed into [0, memory - 1) (without, [0, memory)), so memory = 10^6 + 1
// gives 10^6 tile slots and the bias alone owns the last index. Tile indices of different tiles may coincide (a
// hashing collision): count them with count_collisions while choosing the memory.
// Out-of-range inputs are clamped to [min, max] (wrapped variables are reduced modulo the
// period instead); NaN throws NonFiniteInput naming the input's position, before anything
// is learnt from it. Tile key: (group, tiling, coordinates) -> tile_hash.h, fixed across
// platforms and runs.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/features/collision_counter.h"
#include "core/features/tile_coder_config.h"
#include "core/features/tiling_axis.h"
#include "core/real.h"
#include "core/sparse_vector.h"

namespace horde {

class TileCoder {
 public:
  // Validates (InvalidParameter naming the bad field) and precomputes every axis.
  explicit TileCoder(TileCoderConfig config);

  // Writes the active features of `inputs` (config().input_count doubles) into `out`, whose
  // capacity must be at least active_count() (std::length_error otherwise). No allocation.
  // Thread-safe unless count_collisions is on (the counter is then updated).
  void encode(const double* inputs, SparseVector& out) const;
  // Same, checking that `inputs` holds at least input_count values (std::length_error).
  void encode(std::span<const double> inputs, SparseVector& out) const;
  SparseVector make_output() const;  // an empty SparseVector of capacity active_count()

  std::size_t active_count() const noexcept { return active_count_; }  // sum of tilings (+1 bias)
  Index memory() const noexcept { return config_.memory; }            // features are in [0, memory)
  Index tile_memory() const noexcept { return tile_memory_; }         // slots for tiles: memory - bias
  bool has_bias() const noexcept { return config_.bias; }             // the always-on feature exists
  Index bias_index() const noexcept { return config_.memory - 1; }    // its index, when has_bias()
  const TileCoderConfig& config() const noexcept { return config_; }  // as given (validated)

  bool counts_collisions() const noexcept { return counter_.enabled(); }  // count_collisions was set
  // Distinct tile keys that landed in a slot another key had claimed first (0 when not counting).
  std::uint64_t collisions() const noexcept { return counter_.collisions(); }
  std::size_t occupied_slots() const noexcept { return counter_.occupied(); }  // slots claimed so far
  void reset_collisions() noexcept { counter_.reset(); }  // forget every key: counting starts afresh

 private:
  // A group's place in axes_ and its constants.
  struct Group {
    std::uint32_t first_axis;  // index of its first axis in axes_
    std::uint32_t axis_count;  // variables tiled jointly
    std::uint32_t tilings;     // grids
  };

  // Appends group g's tiles (one per tiling, tiling 0 first) to out.
  void encode_group(std::uint32_t g, const double* inputs, SparseVector& out) const;

  TileCoderConfig config_;
  std::vector<TilingAxis> axes_;  // every group's axes, group after group
  std::vector<Group> groups_;     // parallel to config_.groups
  std::size_t active_count_;      // sum of tilings (+1 bias)
  Index tile_memory_;             // memory - bias
  mutable CollisionCounter counter_;  // diagnostic only; enabled by count_collisions
};

}  // namespace horde
