// A self-contained HTML page that replays a logged game in a browser from a local file:
// the log is embedded as JSON, a canvas draws each frame (same picture as the SVG), with
// play/pause, a frame slider and a speed choice. "#frame=N" in the URL opens frame N paused.
#pragma once

#include <string>

#include "soccer/game_log.h"

namespace horde::soccer {

// The page's HTML text.
std::string render_html_replay(const GameLog& log);
// Writes render_html_replay() to a file; throws std::runtime_error if it cannot.
void write_html_replay(const std::string& path, const GameLog& log);

}  // namespace horde::soccer
