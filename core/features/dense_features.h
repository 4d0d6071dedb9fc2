// Signals used directly as feature values (linear features, raw sensor values): entry k of
// the output is (k, x[inputs[k]]), plus an optional constant 1 after them. Every entry is
// stored, zeros included, so the active count is constant (step sizes are often α / active).
#pragma once

#include <span>
#include <vector>

#include "core/real.h"
#include "core/sparse_vector.h"

namespace horde {

// Plain data, built by the DSL from YAML.
struct DenseFeaturesConfig {
  std::vector<Index> inputs;  // input positions; output entry k carries the value of inputs[k]
  Index input_count = 0;      // length of the input array; every inputs[k] < this
  bool bias = false;          // append (inputs.size(), 1)
};

class DenseFeatures {
 public:
  // InvalidParameter for an input position >= input_count, or for no feature at all.
  explicit DenseFeatures(DenseFeaturesConfig config);

  // Writes active_count() entries into `out` (capacity >= active_count(), std::length_error
  // otherwise). A NaN or infinite input throws NonFiniteInput: it would poison every weight.
  void encode(const double* inputs, SparseVector& out) const;
  // Same, checking that `inputs` holds at least input_count values (std::length_error).
  void encode(std::span<const double> inputs, SparseVector& out) const;
  SparseVector make_output() const;  // an empty SparseVector of capacity active_count()

  std::size_t active_count() const noexcept { return config_.inputs.size() + (config_.bias ? 1 : 0); }
  Index memory() const noexcept { return static_cast<Index>(active_count()); }  // indices are in [0, memory)
  bool has_bias() const noexcept { return config_.bias; }                       // the constant feature exists
  Index bias_index() const noexcept { return static_cast<Index>(config_.inputs.size()); }  // its index
  const DenseFeaturesConfig& config() const noexcept { return config_; }        // as given (validated)

 private:
  DenseFeaturesConfig config_;
};

}  // namespace horde
