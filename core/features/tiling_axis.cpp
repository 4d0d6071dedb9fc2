#include "core/features/tiling_axis.h"

#include <bit>

#include "core/features/non_finite_input.h"

namespace horde {

TilingAxis::TilingAxis(const TileVariable& variable, std::uint32_t tilings, std::uint32_t dimension)
    : min_(variable.min),
      width_(variable.max - variable.min),
      cells_(static_cast<std::uint64_t>(variable.resolution) * tilings),
      odd_(2 * static_cast<std::uint64_t>(dimension) + 1),
      shift_(static_cast<std::uint32_t>(std::countr_zero(tilings))),
      resolution_(variable.resolution),
      input_(variable.input),
      wrap_(variable.wrap) {
  scale_ = static_cast<double>(cells_) / width_;
  last_cell_ = static_cast<double>(cells_ - 1);
}

std::uint64_t TilingAxis::wrapped_cell(double x) const {
  if (!std::isfinite(x)) throw_non_finite(x);
  double t = std::fmod(x - min_, width_);  // in (-width, width)
  if (t < 0) t += width_;
  const double u = t * scale_;
  // Rounding can put u at cells_ for t just below the period: that point is min again.
  const std::uint64_t c = static_cast<std::uint64_t>(u);
  return c < cells_ ? c : 0;
}

void TilingAxis::throw_non_finite(double x) const {
  throw NonFiniteInput("TileCoder", input_, x,
                       wrap_ ? "a wrapped (periodic) variable must be finite" : "NaN cannot be tiled");
}

}  // namespace horde
