#include "core/features/tile_coder.h"

#include <array>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/features/tile_hash.h"

namespace horde {

TileCoder::TileCoder(TileCoderConfig config) : config_(std::move(config)) {
  validate(config_);
  for (const TileGroup& group : config_.groups) {
    groups_.push_back({static_cast<std::uint32_t>(axes_.size()), static_cast<std::uint32_t>(group.variables.size()),
                       group.tilings});
    for (std::size_t d = 0; d < group.variables.size(); ++d)
      axes_.emplace_back(group.variables[d], group.tilings, static_cast<std::uint32_t>(d));
  }
  active_count_ = horde::active_count(config_);
  tile_memory_ = config_.memory - (config_.bias ? 1 : 0);
  if (config_.count_collisions) counter_ = CollisionCounter(tile_memory_);
}

SparseVector TileCoder::make_output() const { return SparseVector(active_count_); }

void TileCoder::encode(std::span<const double> inputs, SparseVector& out) const {
  if (inputs.size() < config_.input_count)
    throw std::length_error("TileCoder::encode: " + std::to_string(inputs.size()) + " inputs given, expected " +
                            std::to_string(config_.input_count));
  encode(inputs.data(), out);
}

void TileCoder::encode(const double* inputs, SparseVector& out) const {
  if (out.capacity() < active_count_)
    throw std::length_error("TileCoder::encode: output capacity " + std::to_string(out.capacity()) +
                            " is below the " + std::to_string(active_count_) + " active features");
  out.clear();
  for (std::uint32_t g = 0; g < groups_.size(); ++g) encode_group(g, inputs, out);
  if (config_.bias) out.push(bias_index());
}

void TileCoder::encode_group(std::uint32_t g, const double* inputs, SparseVector& out) const {
  const Group& group = groups_[g];
  const TilingAxis* axes = axes_.data() + group.first_axis;
  std::array<std::uint64_t, kMaxGroupVariables> cells;  // each axis's sub-cell, computed once
  for (std::uint32_t d = 0; d < group.axis_count; ++d) cells[d] = axes[d].cell(inputs[axes[d].input()]);
  const TilingAxis first = axes[0];  // a local copy stays in registers across push()
  const bool counting = counter_.enabled();
  const Index slots = tile_memory_;
  for (std::uint32_t k = 0; k < group.tilings; ++k) {
    std::uint64_t key = tile_key(g, k, first.coordinate(cells[0], k));
    for (std::uint32_t d = 1; d < group.axis_count; ++d) key = tile_key_extend(key, axes[d].coordinate(cells[d], k));
    const std::uint64_t hash = tile_mix(key);
    const Index slot = tile_slot(hash, slots);
    if (counting) counter_.record(slot, hash);
    out.push(slot);
  }
}

}  // namespace horde
