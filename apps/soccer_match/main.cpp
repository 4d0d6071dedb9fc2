// horde-soccer-match: plays series of 2D soccer games (soccer/) with a fixed role strategy,
// records a game as JSON, SVG or an HTML replay, and prints the calibration table. It reads the
// same soccer_roles configs as `horde run`, through the same loader (schema, FILE:LINE:COL
// errors, includes, Hydra-style overrides); a learning team is `horde run`'s job.
//
//   horde-soccer-match CONFIG [overrides] [--log FILE.json] [--svg FILE.svg] [--svg-cycle N]
//                      [--html FILE.html] [--log-every N]          (record game 0 of the series)
//   horde-soccer-match calibrate CONFIG [overrides] [--sizes 3,5,7] [--opponents a,b,...]
//   horde-soccer-match teams                                      (lists the team presets)
#include <cstdio>
#include <exception>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "apps/horde/load_horde.h"
#include "soccer/game.h"
#include "soccer/game_log.h"
#include "soccer/match.h"
#include "soccer/render_html.h"
#include "soccer/render_svg.h"
#include "soccer/role_series.h"
#include "soccer/soccer_roles.h"
#include "soccer/team.h"

namespace {

using namespace horde::soccer;

// A bad command line (exit status 2, with the usage).
struct Usage : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Outputs {
  std::string log, svg, html;
  int svg_cycle = -1;   // -1: the middle of the game
  int log_every = 5;
  bool any() const { return !log.empty() || !svg.empty() || !html.empty(); }
};

// What the command line holds besides the subcommand.
struct Arguments {
  std::string config;                  // the soccer_roles config
  std::vector<std::string> overrides;  // key=value, +key=value, ~key
  Outputs outputs;
  std::vector<int> sizes = {3, 5, 7};                                         // calibrate
  std::vector<std::string> opponents = {"swarm", "dribbler", "marker", "scram_team"};  // calibrate
};

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, sep);)
    if (!item.empty()) out.push_back(item);
  return out;
}

int to_int(const std::string& flag, const std::string& value) {
  try {
    std::size_t used = 0;
    const int v = std::stoi(value, &used);
    if (used == value.size()) return v;
  } catch (const std::exception&) {
  }
  throw Usage(flag + ": expected an integer, got '" + value + "'");
}

const char* kUsage =
    "usage: horde-soccer-match CONFIG [overrides] [--log FILE.json] [--svg FILE.svg] [--svg-cycle N]\n"
    "                          [--html FILE.html] [--log-every N]\n"
    "       horde-soccer-match calibrate CONFIG [overrides] [--sizes 3,5,7] [--opponents a,b,...]\n"
    "       horde-soccer-match teams\n"
    "CONFIG: a soccer_roles config with a fixed team, e.g. configs/soccer/hand_tuned_5v5.yaml;\n"
    "overrides as for horde run: environment.opponents=swarm environment.games=20 run.seed=7\n";

Arguments parse(const std::vector<std::string>& args, std::size_t first) {
  Arguments a;
  for (std::size_t i = first; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg.rfind("--", 0) == 0) {
      const auto eq = arg.find('=');
      const std::string flag = arg.substr(0, eq);
      std::string value;
      if (eq != std::string::npos) value = arg.substr(eq + 1);
      else if (i + 1 < args.size()) value = args[++i];
      else throw Usage(flag + ": missing value");
      if (flag == "--log") a.outputs.log = value;
      else if (flag == "--svg") a.outputs.svg = value;
      else if (flag == "--html") a.outputs.html = value;
      else if (flag == "--svg-cycle") a.outputs.svg_cycle = to_int(flag, value);
      else if (flag == "--log-every") a.outputs.log_every = to_int(flag, value);
      else if (flag == "--sizes") {
        a.sizes.clear();
        for (const auto& n : split(value, ',')) a.sizes.push_back(to_int(flag, n));
      } else if (flag == "--opponents") a.opponents = split(value, ',');
      else throw Usage("unknown option '" + flag + "'");
    } else if (arg.find('=') != std::string::npos || arg.rfind('~', 0) == 0) {
      a.overrides.push_back(arg);
    } else if (a.config.empty()) {
      a.config = arg;
    } else {
      throw Usage("expected one CONFIG, got '" + a.config + "' and '" + arg + "'");
    }
  }
  if (a.config.empty()) throw Usage("missing CONFIG");
  return a;
}

// The config's series, loaded as `horde run` loads it; exits 2 with its diagnostics if bad.
struct LoadedSeries {
  horde::LoadedHorde loaded;
  const SoccerRolesEnvironment* env = nullptr;
  std::uint64_t seed = 0;
};

LoadedSeries load(const Arguments& a) {
  LoadedSeries s{horde::load_horde(a.config, a.overrides, true)};
  if (!s.loaded.ok()) {
    std::cerr << s.loaded.config.diagnostics.report();
    std::exit(2);
  }
  s.env = dynamic_cast<const SoccerRolesEnvironment*>(s.loaded.compiled.environment.get());
  if (!s.env) throw Usage(a.config + ": not a soccer_roles config");
  if (s.env->config().learning())
    throw Usage(a.config + ": the team learns (environment.team: learner): play it with `horde run`");
  s.seed = s.loaded.compiled.run.seed;
  return s;
}

void record_first_game(const RoleSeriesConfig& c, std::uint64_t seed, const Outputs& out) {
  GameLog log;
  GameOptions options;
  options.team_size = c.team_size;
  options.seed = seed;
  options.game_index = 0;
  options.log = &log;
  options.log_every = out.log_every;
  Game game(c.sim, team_preset(c.team), team_preset(c.opponent(0)), options);
  const int svg_cycle = out.svg_cycle >= 0 ? out.svg_cycle : c.sim.clock.game_cycles / 2;
  LoggedFrame picture = capture_frame(game);
  while (!game.over()) {
    game.step();
    if (game.state().cycle == svg_cycle) picture = capture_frame(game);
  }
  if (!out.log.empty()) log.write_json(out.log);
  if (!out.svg.empty()) write_svg(out.svg, log.meta(), picture);
  if (!out.html.empty()) write_html_replay(out.html, log);
  std::printf("recorded game %llu: %d:%d, %zu frames%s%s%s%s%s%s\n", 0ULL,
              game.result().goals[0], game.result().goals[1], log.frames().size(), out.log.empty() ? "" : ", log ",
              out.log.c_str(), out.svg.empty() ? "" : ", svg ", out.svg.c_str(), out.html.empty() ? "" : ", html ",
              out.html.c_str());
}

int run_match(const Arguments& a) {
  const LoadedSeries s = load(a);
  const RoleSeriesConfig& c = s.env->config();
  std::vector<GameResult> results;
  for (int g = 0; g < c.games; ++g) {
    const GameRecord r = play_fixed_game(c, c.team, s.seed, static_cast<std::uint64_t>(g));
    results.push_back(GameResult{{r.goals_for, r.goals_against}});
  }
  std::string opponents;
  for (const auto& o : c.opponents) opponents += (opponents.empty() ? "" : "/") + o;
  std::printf("%s vs %s, %dv%d, seed %llu, games 0..%d\n", c.team.c_str(), opponents.c_str(), c.team_size, c.team_size,
              static_cast<unsigned long long>(s.seed), c.games - 1);
  std::printf("%s\n", format_series(summarise(results)).c_str());
  if (a.outputs.any()) record_first_game(c, s.seed, a.outputs);
  return 0;
}

int run_calibration(const Arguments& a) {
  const LoadedSeries s = load(a);
  const RoleSeriesConfig& base = s.env->config();
  std::printf("Calibration: %s vs each opponent, %d games per pairing, seed %llu\n\n", base.team.c_str(), base.games,
              static_cast<unsigned long long>(s.seed));
  std::printf("| size | opponent | W/D/L | win %% | loss %% | goal diff mean ± sd | goals for : against |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (int size : a.sizes) {
    for (const auto& opponent : a.opponents) {
      MatchSetup m;
      m.left = base.team;
      m.right = opponent;
      m.team_size = size;
      m.games = base.games;
      m.seed = s.seed;
      team_preset(opponent);  // fail early on a misspelt name
      const SeriesResult r = play_series(base.sim, m);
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
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (!args.empty() && args[0] == "teams") {
      for (const auto& n : team_preset_names()) std::printf("%s\n", n.c_str());
      return 0;
    }
    if (!args.empty() && args[0] == "calibrate") return run_calibration(parse(args, 1));
    return run_match(parse(args, 0));
  } catch (const Usage& e) {
    std::fprintf(stderr, "horde-soccer-match: error: %s\n%s", e.what(), kUsage);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "horde-soccer-match: error: %s\n", e.what());
    return 1;
  }
}
