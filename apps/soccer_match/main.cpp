// horde-soccer-match: plays series of 2D soccer games (soccer/) between named teams.
//
//   horde-soccer-match [MATCH.yaml] [key=value ...]
//       keys: left right team_size games seed first_game n_start n_end m_max sim=FILE
//             sim.<section>.<key>=VALUE (any simulator parameter, see configs/soccer/sim.yaml)
//             log=FILE.json svg=FILE.svg svg_cycle=N html=FILE.html log_every=N (record game 1)
//   horde-soccer-match calibrate [games=200] [seed=1] [sizes=3,5,7] [left=hand_tuned]
//             [opponents=swarm,dribbler,marker,scram_team]   (the table in soccer/README.md)
//   horde-soccer-match teams        (lists the team presets)
#include <cstdio>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

#include "soccer/config_error.h"
#include "soccer/game.h"
#include "soccer/game_log.h"
#include "soccer/match.h"
#include "soccer/match_config.h"
#include "soccer/render_html.h"
#include "soccer/render_svg.h"
#include "soccer/team.h"

namespace {

using namespace horde::soccer;

struct Outputs {
  std::string log, svg, html;
  int svg_cycle = -1;   // -1: the middle of the game
  int log_every = 5;
  bool any() const { return !log.empty() || !svg.empty() || !html.empty(); }
};

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, sep);)
    if (!item.empty()) out.push_back(item);
  return out;
}

int to_int(const std::string& key, const std::string& value) {
  try {
    std::size_t used = 0;
    const int v = std::stoi(value, &used);
    if (used == value.size()) return v;
  } catch (const std::exception&) {
  }
  throw ConfigError(key + " = " + value + ": expected an integer");
}

void usage() {
  std::puts(
      "usage: horde-soccer-match [MATCH.yaml] [key=value ...]\n"
      "         keys: left right team_size games seed first_game n_start n_end m_max sim=FILE\n"
      "               sim.<section>.<key>=VALUE, log=FILE.json svg=FILE.svg svg_cycle=N html=FILE.html log_every=N\n"
      "       horde-soccer-match calibrate [games=200] [seed=1] [sizes=3,5,7] [left=hand_tuned] [opponents=a,b,...]\n"
      "       horde-soccer-match teams");
}

void record_first_game(const MatchConfig& c, const Outputs& out) {
  GameLog log;
  GameOptions options;
  options.team_size = c.setup.team_size;
  options.seed = c.setup.seed;
  options.game_index = c.setup.first_game;
  options.log = &log;
  options.log_every = out.log_every;
  Game game(c.sim, team_preset(c.setup.left), team_preset(c.setup.right), options);
  const int svg_cycle = out.svg_cycle >= 0 ? out.svg_cycle : c.sim.clock.game_cycles / 2;
  LoggedFrame picture = capture_frame(game);
  while (!game.over()) {
    game.step();
    if (game.state().cycle == svg_cycle) picture = capture_frame(game);
  }
  if (!out.log.empty()) log.write_json(out.log);
  if (!out.svg.empty()) write_svg(out.svg, log.meta(), picture);
  if (!out.html.empty()) write_html_replay(out.html, log);
  std::printf("recorded game %llu: %d:%d, %zu frames%s%s%s%s%s%s\n", static_cast<unsigned long long>(c.setup.first_game),
              game.result().goals[0], game.result().goals[1], log.frames().size(), out.log.empty() ? "" : ", log ",
              out.log.c_str(), out.svg.empty() ? "" : ", svg ", out.svg.c_str(), out.html.empty() ? "" : ", html ",
              out.html.c_str());
}

int run_match(const std::vector<std::string>& args) {
  MatchConfig c;
  std::size_t first = 0;
  if (!args.empty() && args[0].find('=') == std::string::npos) {
    c = load_match_config(args[0]);
    first = 1;
  } else {
    c.sim = SimParams{};
  }
  Outputs out;
  for (std::size_t i = first; i < args.size(); ++i) {
    const std::string& a = args[i];
    const auto eq = a.find('=');
    const std::string key = a.substr(0, eq), value = eq == std::string::npos ? "" : a.substr(eq + 1);
    if (key == "log") out.log = value;
    else if (key == "svg") out.svg = value;
    else if (key == "html") out.html = value;
    else if (key == "svg_cycle") out.svg_cycle = to_int(key, value);
    else if (key == "log_every") out.log_every = to_int(key, value);
    else apply_match_override(c, a);
  }
  validate_state_variables(c.variables, c.setup.team_size);
  const MatchSetup& s = c.setup;
  const SeriesResult r = play_series(c.sim, s);
  std::printf("%s vs %s, %dv%d, seed %llu, games %llu..%llu\n", s.left.c_str(), s.right.c_str(), s.team_size, s.team_size,
              static_cast<unsigned long long>(s.seed), static_cast<unsigned long long>(s.first_game),
              static_cast<unsigned long long>(s.first_game + s.games - 1));
  std::printf("%s\n", format_series(r).c_str());
  if (out.any()) record_first_game(c, out);
  return 0;
}

int run_calibration(const std::vector<std::string>& args) {
  MatchSetup base;
  base.games = 200;
  std::vector<int> sizes = {3, 5, 7};
  std::vector<std::string> opponents = {"swarm", "dribbler", "marker", "scram_team"};
  SimParams sim;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    const auto eq = a.find('=');
    const std::string key = a.substr(0, eq), value = eq == std::string::npos ? "" : a.substr(eq + 1);
    if (key == "games") base.games = to_int(key, value);
    else if (key == "seed") base.seed = static_cast<std::uint64_t>(to_int(key, value));
    else if (key == "left") base.left = value;
    else if (key == "sizes") {
      sizes.clear();
      for (const auto& s : split(value, ',')) sizes.push_back(to_int(key, s));
    } else if (key == "opponents") opponents = split(value, ',');
    else if (key.rfind("sim.", 0) == 0) {
      MatchConfig c;
      c.sim = sim;
      apply_match_override(c, a);
      sim = c.sim;
    } else throw ConfigError("calibrate: unknown key '" + key + "' (expected games, seed, sizes, left, opponents, sim.*)");
  }
  std::printf("Calibration: %s vs each opponent, %d games per pairing, seed %llu\n\n", base.left.c_str(), base.games,
              static_cast<unsigned long long>(base.seed));
  std::printf("| size | opponent | W/D/L | win %% | loss %% | goal diff mean ± sd | goals for : against |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (int size : sizes) {
    for (const auto& opponent : opponents) {
      MatchSetup s = base;
      s.team_size = size;
      s.right = opponent;
      team_preset(opponent);  // fail early on a misspelt name
      const SeriesResult r = play_series(sim, s);
      std::printf("| %dv%d | %s | %d/%d/%d | %.0f | %.0f | %+.2f ± %.2f | %.2f : %.2f |\n", size, size, opponent.c_str(),
                  r.wins, r.draws, r.losses, 100.0 * r.wins / r.games(), 100.0 * r.losses / r.games(), r.mean_difference,
                  r.sd_difference, r.mean_for, r.mean_against);
      std::fflush(stdout);
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (!args.empty() && (args[0] == "--help" || args[0] == "-h" || args[0] == "help")) {
      usage();
      return 0;
    }
    if (!args.empty() && args[0] == "teams") {
      for (const auto& n : team_preset_names()) std::printf("%s\n", n.c_str());
      return 0;
    }
    if (!args.empty() && args[0] == "calibrate") return run_calibration(args);
    return run_match(args);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "horde-soccer-match: %s\n", e.what());
    return 2;
  }
}
