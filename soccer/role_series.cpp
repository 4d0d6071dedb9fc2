#include "soccer/role_series.h"

#include <stdexcept>

#include "core/horde/state_archive.h"
#include "soccer/match.h"

namespace horde::soccer {
namespace {

RoleEnvironmentConfig game_config(const RoleSeriesConfig& c, std::uint64_t seed) {
  RoleEnvironmentConfig g;
  g.opponent = c.opponents.front();
  g.team_size = c.team_size;
  g.seed = seed;
  g.variables = c.variables;
  g.decide_on_striker_exit = c.decide_on_striker_exit;
  return g;
}

}  // namespace

GameRecord play_fixed_game(const RoleSeriesConfig& config, const std::string& team, std::uint64_t seed,
                           std::uint64_t index) {
  MatchSetup setup;
  setup.left = team;
  setup.right = config.opponent(index);
  setup.team_size = config.team_size;
  setup.games = 1;
  setup.seed = seed;
  setup.first_game = index;
  const GameResult r = play_game(config.sim, setup, 0);
  GameRecord g;
  g.game = index;
  g.opponent = setup.right;
  g.goals_for = r.goals[0];
  g.goals_against = r.goals[1];
  g.cycles = config.sim.clock.game_cycles;
  return g;
}

RoleSeries::RoleSeries(const SoccerRolesEnvironment& env, const HordeModel& model, std::uint64_t seed,
                       std::size_t threads)
    : env_(env), model_(model), seed_(seed), pool_(threads), game_(env.config().sim, game_config(env.config(), seed)) {
  const RoleSeriesConfig& c = env.config();
  if (!c.learning()) throw std::invalid_argument("RoleSeries: the team plays '" + c.team + "', not learner");
  if (model.environment_signals() != env.signals().size() || model.actions() != env.num_actions())
    throw std::invalid_argument("RoleSeries: the model was not compiled against this soccer_roles environment");
  const std::size_t agents = static_cast<std::size_t>(c.team_size - 1);
  for (std::size_t k = 0; k < agents; ++k) {
    const std::uint64_t agent_seed = Rng::stream(seed, "agent", k + 1).next_u64();
    hordes_.push_back(std::make_unique<Horde>(model, agent_seed, 1));
    // At once, so that no two agents' own weights are resident together.
    if (c.parameter_sharing && k > 0) hordes_.back()->share_weights_of(*hordes_.front());
  }
  observations_.assign(agents, std::vector<double>(env.signals().size(), 0));
  steps_.assign(agents, TimeStep{});
  deciding_.reserve(agents);
}

RoleSeries::~RoleSeries() {
  while (!hordes_.empty()) hordes_.pop_back();  // the owner of shared weights last
}

void RoleSeries::observe(const AgentStep& a, std::uint64_t game, std::vector<double>& out) const {
  std::copy(a.state.begin(), a.state.begin() + a.variable_count, out.begin());
  double* s = out.data() + env_.state_variables();
  auto set = [&](AgentSignal k, double v) { s[static_cast<int>(k)] = v; };
  set(AgentSignal::ball_dx, a.has_previous ? a.pieces.ball_dx : 0);
  set(AgentSignal::cycles, a.has_previous ? a.pieces.cycles : 0);
  set(AgentSignal::crowded, a.has_previous && a.pieces.crowded ? 1 : 0);
  set(AgentSignal::goal_for, a.terminal && a.z > 0 ? 1 : 0);
  set(AgentSignal::goal_against, a.terminal && a.z < 0 ? 1 : 0);
  set(AgentSignal::became_striker, a.pseudo_terminal ? 1 : 0);
  set(AgentSignal::slot, a.slot);
  set(AgentSignal::game, static_cast<double>(game));
  set(AgentSignal::hand_tuned_role, a.hand_tuned_action);
}

void RoleSeries::learn(const AgentStep& a) {
  const std::size_t k = static_cast<std::size_t>(a.slot - 1);
  Horde& h = *hordes_[k];
  if (a.has_previous) {
    if (!h.in_episode()) throw std::logic_error("RoleSeries: a closed decision the agent's Horde did not open");
    h.step(steps_[k]);
  } else {
    h.begin(steps_[k]);
  }
}

GameRecord RoleSeries::play(std::uint64_t index) { return play(index, true); }

GameRecord RoleSeries::play_frozen(std::uint64_t index) { return play(index, false); }

GameRecord RoleSeries::play(std::uint64_t index, bool learning) {
  const RoleSeriesConfig& c = env_.config();
  GameRecord record;
  record.game = index;
  record.opponent = c.opponent(index);
  game_.start_game(index, record.opponent);
  for (const auto& h : hordes_)
    if (learning && h->in_episode())
      throw std::logic_error("RoleSeries: an agent's decision is still open at a game's start");
  bool more = true;
  for (std::uint64_t point = 0; more; ++point) {
    more = game_.advance();
    deciding_.clear();
    for (const AgentStep& a : game_.agents()) {
      const std::size_t k = static_cast<std::size_t>(a.slot - 1);
      observe(a, index, observations_[k]);
      TimeStep& ts = steps_[k];
      ts.observation = observations_[k];
      if (a.has_previous) {
        const bool ends = a.terminal || a.pseudo_terminal || !a.must_act;
        ts.type = ends ? StepType::last : StepType::mid;
        ts.reward = a.reward;
        ts.discount = a.terminal || a.pseudo_terminal ? 0 : 1;
      } else {
        ts.type = StepType::first;
        ts.reward = 0;
        ts.discount = 1;
      }
      record.striker_changes += a.pseudo_terminal ? 1 : 0;
      record.decisions += a.must_act ? 1 : 0;
      deciding_.push_back(&a);
      if (observer_) observer_(point, k, ts);
    }
    if (!learning) {
      for (const AgentStep* a : deciding_) {
        const std::size_t k = static_cast<std::size_t>(a->slot - 1);
        Horde& h = *hordes_[k];
        const Index policy = frozen_policy_ == kNone ? h.model().behaviour() : frozen_policy_;
        if (a->must_act) game_.act(a->slot, static_cast<int>(h.most_likely_action(steps_[k], policy)));
      }
      continue;
    }
    if (c.parameter_sharing) {
      for (const AgentStep* a : deciding_) {  // in slot order, one at a time (see role_series.h)
        Horde& h = *hordes_[static_cast<std::size_t>(a->slot - 1)];
        h.begin_turn();
        learn(*a);
        h.end_turn();
      }
    } else {
      pool_.run(deciding_.size(), [&](std::size_t i) { learn(*deciding_[i]); });
    }
    if (learned_)
      for (const AgentStep* a : deciding_) {
        const std::size_t k = static_cast<std::size_t>(a->slot - 1);
        learned_(k, *hordes_[k]);
      }
    for (const AgentStep* a : deciding_)
      if (a->must_act) game_.act(a->slot, static_cast<int>(hordes_[static_cast<std::size_t>(a->slot - 1)]->action()));
  }
  const GameResult r = game_.game().result();
  record.goals_for = r.goals[0];
  record.goals_against = r.goals[1];
  record.cycles = game_.game().state().cycle;
  return record;
}

void RoleSeries::save(StateWriter& out) const {
  out.io(static_cast<std::uint64_t>(hordes_.size()));
  for (const auto& h : hordes_) {
    const bool started = h->steps() > 0 || h->in_episode();  // an agent may not have decided yet
    out.io(started);
    if (started) h->save(out);
  }
}

void RoleSeries::load(StateReader& in) {
  in.expect(hordes_.size(), "learning agents");
  for (auto& h : hordes_) {
    bool started = false;
    in.io(started);
    if (started) h->load(in);
  }
}

void RoleSeries::load_agent(std::size_t agent, StateReader& in) {
  if (env_.config().parameter_sharing)
    throw std::logic_error("RoleSeries::load_agent: with parameter sharing the agents' weights are one set");
  hordes_.at(agent)->load(in);
}

}  // namespace horde::soccer
