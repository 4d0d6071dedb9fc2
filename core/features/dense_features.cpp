#include "core/features/dense_features.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/check.h"
#include "core/features/non_finite_input.h"

namespace horde {

DenseFeatures::DenseFeatures(DenseFeaturesConfig config) : config_(std::move(config)) {
  if (config_.inputs.empty() && !config_.bias)
    throw InvalidParameter("DenseFeatures: inputs.size() = 0 and bias = false: expected at least one feature");
  for (std::size_t k = 0; k < config_.inputs.size(); ++k)
    if (config_.inputs[k] >= config_.input_count)
      throw InvalidParameter("DenseFeatures: inputs[" + std::to_string(k) + "] = " + std::to_string(config_.inputs[k]) +
                             ": expected an index < input_count = " + std::to_string(config_.input_count));
}

SparseVector DenseFeatures::make_output() const { return SparseVector(active_count()); }

void DenseFeatures::encode(std::span<const double> inputs, SparseVector& out) const {
  if (inputs.size() < config_.input_count)
    throw std::length_error("DenseFeatures::encode: " + std::to_string(inputs.size()) + " inputs given, expected " +
                            std::to_string(config_.input_count));
  encode(inputs.data(), out);
}

void DenseFeatures::encode(const double* inputs, SparseVector& out) const {
  if (out.capacity() < active_count())
    throw std::length_error("DenseFeatures::encode: output capacity " + std::to_string(out.capacity()) +
                            " is below the " + std::to_string(active_count()) + " features");
  out.clear();
  for (std::size_t k = 0; k < config_.inputs.size(); ++k) {
    const Index input = config_.inputs[k];
    const double x = inputs[input];
    if (!std::isfinite(x)) throw NonFiniteInput("DenseFeatures", input, x, "a feature value must be finite");
    out.push(static_cast<Index>(k), static_cast<Real>(x));
  }
  if (config_.bias) out.push(bias_index());
}

}  // namespace horde
