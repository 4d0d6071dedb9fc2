// A picture of one moment of a game as SVG: the field, both teams with uniform numbers and
// roles, each player's target position, the striker(s) ringed, the ball, score and clock.
#pragma once

#include <string>

#include "soccer/game_log.h"

namespace horde::soccer {

// Drawing options.
struct SvgOptions {
  double pixels_per_metre = 30;  // scale
  bool show_targets = true;      // draw target positions and a line to them
};

// SVG text of `frame`.
std::string render_svg(const LogMeta& meta, const LoggedFrame& frame, const SvgOptions& options = {});
// Writes render_svg() to a file; throws std::runtime_error if it cannot.
void write_svg(const std::string& path, const LogMeta& meta, const LoggedFrame& frame, const SvgOptions& options = {});

}  // namespace horde::soccer
