#include "soccer/render_html.h"

#include <fstream>
#include <stdexcept>

namespace horde::soccer {
namespace {

// The page before and after the embedded JSON log.
constexpr const char* kHead = R"HTML(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>Horde soccer replay</title>
<style>
  body { margin: 0; background: #1d1f21; color: #eee; font-family: "DejaVu Sans", sans-serif; }
  #bar { padding: 6px 10px; display: flex; gap: 10px; align-items: center; }
  #slider { flex: 1; }
  #field { display: block; margin: 0 auto; }
  button, select { font-size: 14px; }
</style>
</head>
<body>
<div id="bar">
  <button id="play">Play</button>
  <input id="slider" type="range" min="0" max="0" value="0">
  <select id="speed"><option value="1">1x</option><option value="4" selected>4x</option>
    <option value="16">16x</option><option value="64">64x</option></select>
  <span id="status">loading</span>
</div>
<canvas id="field"></canvas>
<script type="application/json" id="log">)HTML";

constexpr const char* kTail = R"HTML(</script>
<script>
"use strict";
const log = JSON.parse(document.getElementById("log").textContent);
const meta = log.meta, frames = log.frames;
const canvas = document.getElementById("field"), ctx = canvas.getContext("2d");
const slider = document.getElementById("slider"), status = document.getElementById("status");
const margin = 1.2, colours = ["#1f5fd1", "#d1301f"];
let scale = 30, frame = 0, playing = false, last = null;

function resize() {
  scale = Math.max(10, Math.min((window.innerWidth - 20) / (meta.length + 2 * margin),
                                (window.innerHeight - 90) / (meta.width + 2 * margin)));
  canvas.width = Math.round((meta.length + 2 * margin) * scale);
  canvas.height = Math.round((meta.width + 2 * margin) * scale) + 34;
  draw();
}
const px = x => (x + meta.length / 2 + margin) * scale;
const py = y => (meta.width / 2 + margin - y) * scale;

function drawField() {
  const hl = meta.length / 2, hw = meta.width / 2;
  ctx.fillStyle = "#2e8b3a"; ctx.fillRect(0, 0, canvas.width, canvas.height);
  ctx.strokeStyle = "white"; ctx.lineWidth = 2;
  ctx.strokeRect(px(-hl), py(hw), meta.length * scale, meta.width * scale);
  ctx.beginPath(); ctx.moveTo(px(0), py(hw)); ctx.lineTo(px(0), py(-hw)); ctx.stroke();
  ctx.beginPath(); ctx.arc(px(0), py(0), meta.centre_circle * scale, 0, 2 * Math.PI); ctx.stroke();
  for (const end of [-1, 1]) {
    const x0 = end > 0 ? hl - meta.penalty_depth : -hl;
    ctx.strokeRect(px(x0), py(meta.penalty_width / 2), meta.penalty_depth * scale, meta.penalty_width * scale);
    const g0 = end > 0 ? hl : -hl - 0.5;
    ctx.fillStyle = "rgba(221,221,221,0.5)";
    ctx.fillRect(px(g0), py(meta.goal_width / 2), 0.5 * scale, meta.goal_width * scale);
    ctx.strokeRect(px(g0), py(meta.goal_width / 2), 0.5 * scale, meta.goal_width * scale);
  }
}

function drawPlayers(f) {
  const r = Math.max(meta.player_radius, 0.32) * scale;
  f[6].forEach((p, i) => {
    const side = i < meta.team_size ? 0 : 1, number = (i % meta.team_size) + 1;
    const [x, y, h, role, fallen, tx, ty] = p;
    const name = meta.roles[role], striker = name === "SK" || name === "GKSK";
    if (!striker) {
      ctx.strokeStyle = colours[side]; ctx.lineWidth = 1; ctx.setLineDash([4, 3]);
      ctx.beginPath(); ctx.moveTo(px(x), py(y)); ctx.lineTo(px(tx), py(ty)); ctx.stroke();
      ctx.setLineDash([]); ctx.lineWidth = 2;
      const cx = px(tx), cy = py(ty);
      ctx.beginPath(); ctx.moveTo(cx - 5, cy - 5); ctx.lineTo(cx + 5, cy + 5);
      ctx.moveTo(cx - 5, cy + 5); ctx.lineTo(cx + 5, cy - 5); ctx.stroke();
    }
    if (striker) {
      ctx.strokeStyle = "#ffe000"; ctx.lineWidth = 4;
      ctx.beginPath(); ctx.arc(px(x), py(y), r + 6, 0, 2 * Math.PI); ctx.stroke();
    }
    ctx.fillStyle = fallen ? "#888888" : colours[side]; ctx.strokeStyle = "black"; ctx.lineWidth = 2;
    ctx.beginPath(); ctx.arc(px(x), py(y), r, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
    ctx.lineWidth = 3; ctx.beginPath(); ctx.moveTo(px(x), py(y));
    ctx.lineTo(px(x + Math.cos(h) * r / scale * 1.6), py(y + Math.sin(h) * r / scale * 1.6)); ctx.stroke();
    ctx.fillStyle = "white"; ctx.textAlign = "center"; ctx.textBaseline = "middle";
    ctx.font = "bold " + Math.round(r * 1.1) + "px DejaVu Sans, sans-serif";
    ctx.fillText(String(number), px(x), py(y));
    ctx.font = "12px DejaVu Sans, sans-serif"; ctx.textBaseline = "alphabetic";
    ctx.fillText(name, px(x), py(y) + r + 14);
  });
}

function draw() {
  if (!frames.length) return;
  const f = frames[frame];
  drawField();
  drawPlayers(f);
  ctx.fillStyle = "#ff8c00"; ctx.strokeStyle = "white"; ctx.lineWidth = 2;
  ctx.beginPath(); ctx.arc(px(f[4]), py(f[5]), Math.max(meta.ball_radius * scale, 6), 0, 2 * Math.PI);
  ctx.fill(); ctx.stroke();
  const seconds = Math.floor(f[0] * meta.cycle_seconds);
  ctx.fillStyle = "white"; ctx.font = "20px DejaVu Sans, sans-serif"; ctx.textAlign = "left";
  ctx.fillText(meta.left + " " + f[2] + " : " + f[3] + " " + meta.right + "   " + Math.floor(seconds / 60) + ":" +
               String(seconds % 60).padStart(2, "0") + "  cycle " + f[0] + "  " + meta.modes[f[1]], 12, canvas.height - 10);
  slider.value = frame;
  status.textContent = "frame " + frame + " / " + frames.length + "  cycle " + f[0];
}

function tick(now) {
  if (!playing) return;
  if (last !== null && frames.length > 1) {
    const cyclesPerFrame = Math.max(1, frames[1][0] - frames[0][0]);
    const advance = (now - last) / 1000 / meta.cycle_seconds / cyclesPerFrame * Number(document.getElementById("speed").value);
    frame = Math.min(frames.length - 1, frame + Math.max(0, Math.round(advance)));
    if (Math.round(advance) > 0) last = now;
    if (frame === frames.length - 1) { playing = false; document.getElementById("play").textContent = "Play"; }
  } else {
    last = now;
  }
  draw();
  requestAnimationFrame(tick);
}

document.getElementById("play").onclick = () => {
  playing = !playing; last = null;
  document.getElementById("play").textContent = playing ? "Pause" : "Play";
  if (playing) requestAnimationFrame(tick);
};
slider.max = Math.max(0, frames.length - 1);
slider.oninput = () => { frame = Number(slider.value); draw(); };
const match = /frame=(\d+)/.exec(window.location.hash);
if (match) frame = Math.min(frames.length - 1, Number(match[1]));
window.addEventListener("resize", resize);
resize();
</script>
</body>
</html>
)HTML";

}  // namespace

std::string render_html_replay(const GameLog& log) {
  std::string json = log.to_json();
  // "</" would end the script element early.
  for (std::size_t at = json.find("</"); at != std::string::npos; at = json.find("</", at + 3)) json.replace(at, 2, "<\\/");
  return std::string(kHead) + json + kTail;
}

void write_html_replay(const std::string& path, const GameLog& log) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write HTML replay " + path);
  out << render_html_replay(log);
}

}  // namespace horde::soccer
