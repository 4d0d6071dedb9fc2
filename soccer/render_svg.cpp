#include "soccer/render_svg.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <algorithm>
#include <fstream>
#include <stdexcept>

#include "soccer/game_state.h"

namespace horde::soccer {
namespace {

constexpr double kMargin = 1.2;  // metres of grass drawn around the lines
constexpr const char* kTeamColour[2] = {"#1f5fd1", "#d1301f"};

class Canvas {
 public:
  Canvas(const LogMeta& meta, double scale) : meta_(meta), s_(scale) {}
  double px(double x) const { return (x + meta_.length / 2 + kMargin) * s_; }
  double py(double y) const { return (meta_.width / 2 + kMargin - y) * s_; }
  double len(double m) const { return m * s_; }
  double width() const { return (meta_.length + 2 * kMargin) * s_; }
  double height() const { return (meta_.width + 2 * kMargin) * s_ + 34; }

  void add(const char* fmt, ...) __attribute__((format(printf, 2, 3))) {
    char buf[512];
    va_list args;
    va_start(args, fmt);
    std::vsnprintf(buf, sizeof buf, fmt, args);
    va_end(args);
    out += buf;
  }
  void rect(double x0, double y0, double x1, double y1, const char* style) {
    add("<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" %s/>\n", px(std::min(x0, x1)), py(std::max(y0, y1)),
        len(std::fabs(x1 - x0)), len(std::fabs(y1 - y0)), style);
  }
  std::string out;

 private:
  const LogMeta& meta_;
  double s_;
};

void draw_field(Canvas& c, const LogMeta& m) {
  const double hl = m.length / 2, hw = m.width / 2;
  c.add("<rect x=\"0\" y=\"0\" width=\"%.0f\" height=\"%.0f\" fill=\"#2e8b3a\"/>\n", c.width(), c.height());
  const char* line = "fill=\"none\" stroke=\"white\" stroke-width=\"2\"";
  c.rect(-hl, -hw, hl, hw, line);
  c.add("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"white\" stroke-width=\"2\"/>\n", c.px(0), c.py(hw),
        c.px(0), c.py(-hw));
  c.add("<circle cx=\"%.1f\" cy=\"%.1f\" r=\"%.1f\" %s/>\n", c.px(0), c.py(0), c.len(m.centre_circle), line);
  for (double end : {-1.0, 1.0}) {
    c.rect(end * hl, -m.penalty_width / 2, end * (hl - m.penalty_depth), m.penalty_width / 2, line);
    c.rect(end * hl, -m.goal_width / 2, end * (hl + 0.5), m.goal_width / 2,
           "fill=\"#dddddd\" fill-opacity=\"0.5\" stroke=\"white\" stroke-width=\"2\"");
  }
}

void draw_players(Canvas& c, const LogMeta& m, const LoggedFrame& f, const SvgOptions& o) {
  const double r = std::max(m.player_radius, 0.32);  // drawn larger than life to stay legible
  for (Side side : {Side::kLeft, Side::kRight}) {
    const int s = side_index(side);
    for (int k = 0; k < m.team_size; ++k) {
      const LoggedPlayer& p = f.players[player_index(side, k)];
      const bool striker = p.role == Role::kSK || p.role == Role::kGKSK;
      if (o.show_targets && !striker) {
        c.add("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" stroke-width=\"1\" stroke-dasharray=\"4,3\"/>\n",
              c.px(p.x), c.py(p.y), c.px(p.target_x), c.py(p.target_y), kTeamColour[s]);
        const double tx = c.px(p.target_x), ty = c.py(p.target_y), d = 5;
        c.add("<path d=\"M%.1f %.1fL%.1f %.1fM%.1f %.1fL%.1f %.1f\" stroke=\"%s\" stroke-width=\"2\"/>\n", tx - d, ty - d,
              tx + d, ty + d, tx - d, ty + d, tx + d, ty - d, kTeamColour[s]);
      }
      if (striker)
        c.add("<circle cx=\"%.1f\" cy=\"%.1f\" r=\"%.1f\" fill=\"none\" stroke=\"#ffe000\" stroke-width=\"4\"/>\n", c.px(p.x),
              c.py(p.y), c.len(r) + 6);
      c.add("<circle cx=\"%.1f\" cy=\"%.1f\" r=\"%.1f\" fill=\"%s\" stroke=\"%s\" stroke-width=\"2\"/>\n", c.px(p.x), c.py(p.y),
            c.len(r), p.fallen ? "#888888" : kTeamColour[s], "black");
      const double hx = p.x + std::cos(p.heading) * r * 1.6, hy = p.y + std::sin(p.heading) * r * 1.6;
      c.add("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"black\" stroke-width=\"3\"/>\n", c.px(p.x),
            c.py(p.y), c.px(hx), c.py(hy));
      c.add("<text x=\"%.1f\" y=\"%.1f\" font-size=\"%.0f\" font-family=\"DejaVu Sans, sans-serif\" font-weight=\"bold\" "
            "fill=\"white\" text-anchor=\"middle\" dominant-baseline=\"central\">%d</text>\n",
            c.px(p.x), c.py(p.y), c.len(r) * 1.1, k + 1);
      c.add("<text x=\"%.1f\" y=\"%.1f\" font-size=\"12\" font-family=\"DejaVu Sans, sans-serif\" fill=\"white\" "
            "text-anchor=\"middle\">%s</text>\n",
            c.px(p.x), c.py(p.y) + c.len(r) + 14, std::string(role_name(p.role)).c_str());
    }
  }
}

}  // namespace

std::string render_svg(const LogMeta& meta, const LoggedFrame& f, const SvgOptions& o) {
  Canvas c(meta, o.pixels_per_metre);
  c.add("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\">\n", c.width(),
        c.height(), c.width(), c.height());
  draw_field(c, meta);
  draw_players(c, meta, f, o);
  c.add("<circle cx=\"%.1f\" cy=\"%.1f\" r=\"%.1f\" fill=\"#ff8c00\" stroke=\"white\" stroke-width=\"2\"/>\n", c.px(f.ball_x),
        c.py(f.ball_y), std::max(c.len(meta.ball_radius), 6.0));
  const int seconds = static_cast<int>(f.cycle * meta.cycle_seconds);
  c.add("<text x=\"12\" y=\"%.0f\" font-size=\"20\" font-family=\"DejaVu Sans, sans-serif\" fill=\"white\">"
        "<tspan fill=\"#9cc3ff\">%s</tspan> %d : %d <tspan fill=\"#ffb0a6\">%s</tspan>   %d:%02d  cycle %d  %s</text>\n",
        c.height() - 10, meta.left_team.c_str(), f.score[0], f.score[1], meta.right_team.c_str(), seconds / 60, seconds % 60,
        f.cycle, play_mode_name(f.mode));
  c.add("</svg>\n");
  return c.out;
}

void write_svg(const std::string& path, const LogMeta& meta, const LoggedFrame& frame, const SvgOptions& options) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write SVG " + path);
  out << render_svg(meta, frame, options);
}

}  // namespace horde::soccer
