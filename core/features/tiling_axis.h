// One variable of a tiling group, seen as an axis of the group's offset grids (Sutton & Barto
// 2nd ed. §9.5.4). The axis is cut into resolution x tilings sub-cells of width w/n (w the
// tile width, n the tilings); tiling k's tiles are n sub-cells wide and displaced by k(2d+1)
// sub-cells along axis d, the asymmetric odd displacement (1, 3, 5, 7, ...).
#pragma once

#include <cmath>
#include <cstdint>

#include "core/features/tile_coder_config.h"
#include "core/real.h"

namespace horde {

class TilingAxis {
 public:
  // `dimension` d is the variable's position in its group; `tilings` a power of two.
  // Expects a variable that passed validate().
  TilingAxis(const TileVariable& variable, std::uint32_t tilings, std::uint32_t dimension);

  Index input() const noexcept { return input_; }           // position of the variable in the input array
  std::uint64_t cells() const noexcept { return cells_; }   // resolution x tilings sub-cells

  // The sub-cell in [0, cells()) that holds x. Non-wrapped axes clamp: x <= min falls in the
  // first sub-cell, x >= max in the last (max itself belongs to the last, not to a cell of
  // its own). Wrapped axes reduce x modulo max - min, so min and max share a sub-cell.
  // Throws NonFiniteInput for NaN, and for +-inf on a wrapped axis (no angle is infinite).
  std::uint64_t cell(double x) const {
    const double u = (x - min_) * scale_;  // position in sub-cells
    if (!wrap_) {
      if (!(u > 0)) {                      // at or below min, or NaN
        if (std::isnan(x)) throw_non_finite(x);
        return 0;
      }
      return u < last_cell_ ? static_cast<std::uint64_t>(u) : cells_ - 1;
    }
    if (u >= 0 && u < last_cell_) return static_cast<std::uint64_t>(u);  // inside one period
    return wrapped_cell(x);
  }

  // The tile coordinate of sub-cell `cell` in tiling k: floor((cell + k(2d+1)) / n), taken
  // modulo resolution on a wrapped axis. Below 2^32 for every validated configuration.
  std::uint64_t coordinate(std::uint64_t cell, std::uint32_t tiling) const noexcept {
    std::uint64_t c = (cell + static_cast<std::uint64_t>(tiling) * odd_) >> shift_;
    if (wrap_ && c >= resolution_) {
      c -= resolution_;                   // c < resolution + 2d + 1, so this is c mod resolution
      if (c >= resolution_) c %= resolution_;  // unless resolution < 2d + 1: a division, rarely
    }
    return c;
  }

 private:
  std::uint64_t wrapped_cell(double x) const;     // cell() of a periodic axis outside the first period
  [[noreturn]] void throw_non_finite(double x) const;  // the NonFiniteInput naming input_

  double min_;            // lower end of the range
  double width_;          // max - min: the period of a wrapped axis
  double scale_;          // cells_ / width_: sub-cells per unit, so no division per call
  double last_cell_;      // cells_ - 1 as a double: u at or past it lands in the last sub-cell
  std::uint64_t cells_;   // resolution x tilings
  std::uint64_t odd_;     // 2d + 1: this axis's displacement per tiling, in sub-cells
  std::uint32_t shift_;   // log2(tilings): dividing a sub-cell index by n is a shift
  std::uint32_t resolution_;  // tiles across the range
  Index input_;           // position of the variable in the input array
  bool wrap_;             // periodic
};

}  // namespace horde
