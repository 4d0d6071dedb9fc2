// Logging and rendering: the JSON log, the SVG picture, and the HTML replay in headless Chromium.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "soccer/game.h"
#include "soccer/game_log.h"
#include "soccer/render_html.h"
#include "soccer/render_svg.h"
#include "soccer/team.h"

namespace horde::soccer {
namespace {

namespace fs = std::filesystem;

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

GameLog short_game(int cycles, int every) {
  SimParams p;
  p.clock.game_cycles = cycles;
  GameLog log;
  GameOptions o;
  o.team_size = 3;
  o.log = &log;
  o.log_every = every;
  Game game(p, team_preset("hand_tuned"), team_preset("dribbler"), o);
  game.play();
  return log;
}

TEST(GameLog, RecordsEveryNthCycle) {
  const GameLog log = short_game(1000, 10);
  ASSERT_EQ(log.frames().size(), 101u);  // the start plus cycles 10, 20, ..., 1000
  EXPECT_EQ(log.frames()[0].cycle, 0);
  EXPECT_EQ(log.frames()[1].cycle, 10);
  EXPECT_EQ(log.frames().back().cycle, 1000);
  EXPECT_EQ(log.frames().back().mode, PlayMode::kGameOver);
  EXPECT_EQ(log.meta().team_size, 3);
  const std::string json = log.to_json();
  EXPECT_EQ(json.rfind("{\"meta\":{\"left\":\"hand_tuned\",\"right\":\"dribbler\",\"team_size\":3", 0), 0u);
  EXPECT_EQ(count(json, "],["), 101 * 6 - 101 + 100);  // between players of a frame and between frames
}

TEST(Svg, ShowsFieldPlayersNumbersRolesTargetsAndBall) {
  const GameLog log = short_game(600, 600);
  const LoggedFrame& f = log.frames().back();
  const std::string svg = render_svg(log.meta(), f);
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
  EXPECT_NE(svg.find("hand_tuned"), std::string::npos);
  EXPECT_NE(svg.find(">GK</text>"), std::string::npos);
  EXPECT_NE(svg.find(">3</text>"), std::string::npos);
  EXPECT_GE(count(svg, "stroke-dasharray"), 1);  // a line to a target position
  // 6 players + centre circle + ball (+ striker rings).
  EXPECT_GE(count(svg, "<circle"), 8);
  EXPECT_NE(svg.find("fill=\"#ff8c00\""), std::string::npos);  // the ball
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(HtmlReplay, ChromiumDrawsTheLoggedGame) {
  const char* candidates[] = {"/usr/bin/chromium", "/usr/bin/chromium-browser"};
  std::string chromium;
  for (const char* c : candidates)
    if (fs::exists(c)) chromium = c;
  if (chromium.empty()) GTEST_SKIP() << "chromium is not installed (Debian package 'chromium'); replay not checked";

  const GameLog log = short_game(3000, 10);
  const fs::path dir = fs::temp_directory_path() / ("horde_soccer_html_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path page = dir / "replay.html", png = dir / "shot.png", dom = dir / "dom.html";
  write_html_replay(page.string(), log);
  const std::string flags =
      " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking"
      " --disable-component-update --disable-sync --user-data-dir=" + (dir / "profile").string();
  const std::string url = "file://" + page.string() + "#frame=150";
  // Screenshot and DOM dump side by side (each browser start takes seconds), separate profiles.
  // A hung browser must not hang the suite.
  chromium = "timeout 120 " + chromium;
  const std::string shot = chromium + flags + "-shot --window-size=1000,760 --screenshot=" + png.string() + " '" +
                           url + "' > " + (dir / "log.txt").string() + " 2>&1";
  const std::string dump = chromium + flags + "-dom --dump-dom '" + url + "' > " + dom.string() + " 2>/dev/null";
  ASSERT_EQ(std::system(("(" + shot + ") & (" + dump + "); wait").c_str()), 0);
  ASSERT_TRUE(fs::exists(png)) << read(dir / "log.txt");

  // The script ran: it parsed all 301 frames and shows the one asked for.
  const std::string html = read(dom);
  EXPECT_NE(html.find("frame 150 / 301  cycle 1500"), std::string::npos) << html.substr(0, 600);
  // The screenshot is a real PNG of the window size with a drawn field (not a blank page).
  const std::string image = read(png);
  ASSERT_GT(image.size(), 24u);
  EXPECT_EQ(image.substr(1, 3), "PNG");
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(image[at]) << 24) | (static_cast<unsigned char>(image[at + 1]) << 16) |
           (static_cast<unsigned char>(image[at + 2]) << 8) | static_cast<unsigned char>(image[at + 3]);
  };
  EXPECT_EQ(be32(16), 1000u);
  EXPECT_EQ(be32(20), 760u);
  EXPECT_GT(image.size(), 20000u);  // a blank page of this size compresses to a few kB
  fs::remove_all(dir);
}

}  // namespace
}  // namespace horde::soccer
