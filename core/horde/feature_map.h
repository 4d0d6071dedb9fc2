// A compiled feature map φ: the full signal vector of one state -> a sparse feature vector.
// One virtual call per map per step (never per feature); each distinct map is evaluated once
// per step and shared by every demon that names it.
#pragma once

#include <cstddef>
#include <memory>
#include <span>

#include "core/features/dense_features.h"
#include "core/features/tile_coder.h"
#include "core/real.h"
#include "core/sparse_vector.h"

namespace horde {

class FeatureMap {
 public:
  virtual ~FeatureMap() = default;
  virtual void encode(std::span<const double> signals, SparseVector& out) const = 0;  // φ(s) into out
  virtual std::size_t max_active() const noexcept = 0;  // capacity out needs
  virtual Index memory() const noexcept = 0;            // feature indices are below it
};

// Hashed tile coding whose TileVariable::input fields are positions in the signal vector.
class TileFeatureMap final : public FeatureMap {
 public:
  explicit TileFeatureMap(TileCoderConfig config) : coder_(std::move(config)) {}
  void encode(std::span<const double> signals, SparseVector& out) const override { coder_.encode(signals, out); }
  std::size_t max_active() const noexcept override { return coder_.active_count(); }
  Index memory() const noexcept override { return coder_.memory(); }
  const TileCoder& coder() const noexcept { return coder_; }

 private:
  TileCoder coder_;
};

// Signals used directly as feature values (DenseFeaturesConfig::inputs are signal positions).
class DenseFeatureMap final : public FeatureMap {
 public:
  explicit DenseFeatureMap(DenseFeaturesConfig config) : dense_(std::move(config)) {}
  void encode(std::span<const double> signals, SparseVector& out) const override { dense_.encode(signals, out); }
  std::size_t max_active() const noexcept override { return dense_.active_count(); }
  Index memory() const noexcept override { return dense_.memory(); }

 private:
  DenseFeatures dense_;
};

// Tabular features: the signal at `input`, rounded down, selects one of `size` features
// (index = value). A value outside [0, size) is an error: it names a state the table lacks.
class OneHotFeatureMap final : public FeatureMap {
 public:
  OneHotFeatureMap(Index input, Index size);  // InvalidParameter unless size >= 1
  void encode(std::span<const double> signals, SparseVector& out) const override;
  std::size_t max_active() const noexcept override { return 1; }
  Index memory() const noexcept override { return size_; }

 private:
  Index input_;  // signal position
  Index size_;   // number of features
};

}  // namespace horde
