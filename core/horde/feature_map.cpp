#include "core/horde/feature_map.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/check.h"

namespace horde {

OneHotFeatureMap::OneHotFeatureMap(Index input, Index size) : input_(input), size_(size) {
  require_at_least_one("OneHotFeatureMap", "size", size);
}

void OneHotFeatureMap::encode(std::span<const double> signals, SparseVector& out) const {
  const double x = signals[input_];
  if (!(x >= 0 && x < static_cast<double>(size_)))
    throw std::domain_error("one_hot features: signal value " + std::to_string(x) + " is outside [0, " +
                            std::to_string(size_) + ")");
  out.clear();
  out.push(static_cast<Index>(std::floor(x)));
}

}  // namespace horde
