#include "soccer/soccer_roles.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/horde/builders.h"
#include "soccer/param_table.h"
#include "soccer/roles.h"
#include "soccer/team.h"

namespace horde::soccer {
namespace {

constexpr const char* kAgentSignalNames[] = {"ball_dx", "cycles", "crowded", "goal_for", "goal_against",
                                             "became_striker", "slot", "game", "hand_tuned_role"};
static_assert(std::size(kAgentSignalNames) == static_cast<std::size_t>(AgentSignal::count));

// Every signal's range: distances up to the field diagonal (unknown players are placed
// there), angles halved into [-pi/2, pi/2], flags 0/1.
std::vector<std::optional<SignalRange>> signal_ranges(const RoleSeriesConfig& c) {
  const double far = std::hypot(c.sim.field.length, c.sim.field.width);
  const double half_pi = std::numbers::pi / 2;
  std::vector<std::optional<SignalRange>> ranges;
  for (const std::string& name : state_variable_names(c.variables)) {
    const bool angle = name == "hbo" || name.front() == 'y' || name.back() == 'x';
    ranges.push_back(angle ? SignalRange{-half_pi, half_pi} : SignalRange{0, far});
  }
  const double length = c.sim.field.length + 2 * c.sim.field.player_border;
  ranges.push_back(SignalRange{-length, length});                                     // ball_dx
  ranges.push_back(SignalRange{0, static_cast<double>(c.sim.clock.role_decision_cycles)});  // cycles
  for (int flag = 0; flag < 4; ++flag) ranges.push_back(SignalRange{0, 1});           // crowded .. became_striker
  ranges.push_back(SignalRange{0, static_cast<double>(std::max(c.team_size - 1, 1))});  // slot
  ranges.push_back(SignalRange{0, static_cast<double>(std::max(c.games, 1))});          // game
  ranges.push_back(SignalRange{0, kChoosableRoles - 1.0});                              // hand_tuned_role
  return ranges;
}

void validate(const RoleSeriesConfig& c) {
  if (c.team_size < 1 || c.team_size > kMaxTeamSize)
    throw std::invalid_argument("team_size: " + std::to_string(c.team_size) + " players per side; expected 1 to " +
                                std::to_string(kMaxTeamSize));
  if (c.learning() && c.team_size < 2)
    throw std::invalid_argument("team_size: a learning team needs at least 2 players (the goalie does not learn)");
  if (c.opponents.empty()) throw std::invalid_argument("opponents: expected at least one team preset");
  validate_state_variables(c.variables, c.team_size);
  validate_relations(c.sim);
}

// The simulator parameters as nested record parameters: `sim: {clock: {...}, ball: {...}}`,
// with the defaults of configs/soccer/sim.yaml (a default SimParams) and the table's ranges.
ParamSpec sim_param() {
  SimParams defaults;
  std::vector<ParamSpec> sections;
  for (const ParamEntry& e : param_table(defaults)) {
    const std::string section = e.path.substr(0, e.path.find('.'));
    const std::string key = e.path.substr(e.path.find('.') + 1);
    if (sections.empty() || sections.back().name != section)
      sections.push_back(record_param(section, "simulator parameters: " + section, {}));
    const std::string doc = "configs/soccer/sim.yaml: " + e.path;
    ParamSpec p;
    switch (e.kind) {
      case ParamEntry::Kind::kDouble: p = bounded(number_param(key, doc, *static_cast<double*>(e.target)), e.lo, e.hi); break;
      case ParamEntry::Kind::kInt:
        p = bounded(integer_param(key, doc, *static_cast<int*>(e.target)), e.lo, e.hi);
        break;
      case ParamEntry::Kind::kBool: p = boolean_param(key, doc, *static_cast<bool*>(e.target)); break;
      case ParamEntry::Kind::kPerceptionMode:
        p = text_param(key, doc, {"realistic", "noiseless-cone", "full-state"},
                       perception_mode_name(*static_cast<PerceptionMode*>(e.target)));
        break;
    }
    sections.back().fields.push_back(std::move(p));
  }
  return record_param("sim", "simulator parameters (configs/soccer/sim.yaml has each one's meaning and source)",
                      std::move(sections));
}

// The simulator parameters a validated Params holds ("sim.ball.roll_tau", ...).
SimParams sim_from(const Params& p) {
  SimParams sim;
  for (const ParamEntry& e : param_table(sim)) {
    const std::string key = "sim." + e.path;
    switch (e.kind) {
      case ParamEntry::Kind::kDouble: *static_cast<double*>(e.target) = p.number(key); break;
      case ParamEntry::Kind::kInt: *static_cast<int*>(e.target) = static_cast<int>(p.integer(key)); break;
      case ParamEntry::Kind::kBool: *static_cast<bool*>(e.target) = p.boolean(key); break;
      case ParamEntry::Kind::kPerceptionMode: {
        const std::string& mode = p.text(key);
        for (PerceptionMode m : {PerceptionMode::kRealistic, PerceptionMode::kNoiselessCone, PerceptionMode::kFullState})
          if (mode == perception_mode_name(m)) *static_cast<PerceptionMode*>(e.target) = m;
        break;
      }
    }
  }
  return sim;
}

std::vector<std::string> opponent_names() {
  std::vector<std::string> names;
  for (const std::string& n : team_preset_names())
    if (n != "learner") names.push_back(n);
  return names;
}

RoleSeriesConfig config_from(const Params& p) {
  RoleSeriesConfig c;
  c.sim = sim_from(p);
  c.team_size = static_cast<int>(p.integer("team_size"));
  c.opponents = p.names("opponents");
  c.games = static_cast<int>(p.integer("games"));
  c.team = p.text("team");
  c.parameter_sharing = p.boolean("parameter_sharing");
  c.decide_on_striker_exit = p.boolean("decide_on_striker_exit");
  c.variables.n_start = static_cast<int>(p.integer("state_variables.n_start"));
  const auto n_end = p.integer("state_variables.n_end"), m_max = p.integer("state_variables.m_max");
  c.variables.n_end = n_end == 0 ? c.team_size : static_cast<int>(n_end);
  c.variables.m_max = m_max < 0 ? c.team_size : static_cast<int>(m_max);
  return c;
}

TypeEntry<EnvironmentBuilder> soccer_roles_entry() {
  ParamSpec opponents = typed_param("opponents", ParamSpec::Type::texts,
                                    "the opponent preset, or a list played round robin by game index", false);
  opponents.choices = opponent_names();
  opponents.fallback = std::vector<std::string>{"marker"};
  std::vector<std::string> teams = team_preset_names();
  ParamSpec variables = record_param(
      "state_variables", "the paper's state variables: teammates n_start..n_end, the m_max opponents nearest the ball",
      {bounded(integer_param("n_start", "first teammate (uniform number)", 1), 1, kMaxTeamSize),
       bounded(integer_param("n_end", "last teammate (0: the team size)", 0), 0, kMaxTeamSize),
       bounded(integer_param("m_max", "opponents considered (-1: the team size)", -1), -1, kMaxTeamSize)});
  return {"soccer_roles",
          "RoboCup 3D role assignment (the paper's experiment): each learning agent picks one of 12 roles every 2 s; "
          "signals: the state variables, ball_dx, cycles, crowded, goal_for, goal_against, became_striker, slot, game, "
          "hand_tuned_role",
          {bounded(integer_param("team_size", "players per side", 3), 1, kMaxTeamSize),
           opponents,
           bounded(integer_param("games", "games in the series", 200), 1, 1000000),
           text_param("team", "our role assignment: learner (the demons) or a fixed strategy", teams, "learner"),
           variables,
           boolean_param("parameter_sharing",
                         "the learning agents update one set of weights, each with its own traces, taking turns in "
                         "slot order (false: independent learners, each with its own weights, as in the paper)",
                         false),
           boolean_param("decide_on_striker_exit",
                         "an agent that stops being the striker takes a role at once, as the baselines do (false: it "
                         "keeps its last role until the next 2 s decision point, the paper's learning interface)",
                         false),
           sim_param()},
          [](const Params& p) -> std::unique_ptr<Environment> {
            return std::make_unique<SoccerRolesEnvironment>(config_from(p));
          }};
}

}  // namespace

std::vector<std::string> soccer_signal_names(const StateVariableConfig& variables) {
  std::vector<std::string> names = state_variable_names(variables);
  names.insert(names.end(), std::begin(kAgentSignalNames), std::end(kAgentSignalNames));
  return names;
}

SoccerRolesEnvironment::SoccerRolesEnvironment(RoleSeriesConfig config)
    : Environment("soccer_roles",
                  (validate(config), SignalTable(soccer_signal_names(config.variables), signal_ranges(config))),
                  kChoosableRoles, 0),
      config_(std::move(config)),
      state_variables_(static_cast<std::size_t>(state_variable_count(config_.variables))) {}

void SoccerRolesEnvironment::begin_episode(Rng&) {
  throw std::logic_error("soccer_roles is played by the series driver (horde run), one Horde per learning agent; "
                         "it has no single-agent reset()");
}

Environment::Outcome SoccerRolesEnvironment::transition(Index, Rng&) {
  throw std::logic_error("soccer_roles is played by the series driver (horde run); it has no single-agent step()");
}

void register_soccer_environments() {
  static const bool registered = [] {
    register_environment(soccer_roles_entry());
    return true;
  }();
  (void)registered;
}

}  // namespace horde::soccer
