// One game: the cycle loop that ties perception, communication, decisions, physics and the
// referee together. Deterministic: every random number comes from streams derived from
// (seed, game index, subsystem, agent). No allocation per cycle.
#pragma once

#include <array>
#include <cstdint>
#include <memory>

#include "core/rng.h"
#include "soccer/agent_control.h"
#include "soccer/behavior.h"
#include "soccer/game_state.h"
#include "soccer/params.h"
#include "soccer/perception.h"
#include "soccer/referee.h"
#include "soccer/role_strategy.h"
#include "soccer/team.h"
#include "soccer/world_model.h"

namespace horde::soccer {

// Records frames when GameOptions::log is set (game_log.h).
class GameLog;

// How a game is set up (besides the simulator parameters and the teams).
struct GameOptions {
  int team_size = 3;               // players per side, 1..11
  std::uint64_t seed = 1;          // run seed
  std::uint64_t game_index = 0;    // which game of a series (a different stream per game)
  int first_kickoff = -1;          // -1: coin toss, 0: left kicks off, 1: right kicks off
  bool hash_trace = false;         // fold the state of every cycle into trace_hash()
  GameLog* log = nullptr;          // record frames here if not null
  int log_every = 1;               // ... every this many cycles
};

// Counters for tests, calibration and the README.
struct GameStats {
  std::array<int, 2> kicks{};         // kicks executed per side
  std::array<int, 2> shots_saved{};   // saves by each side's goalie
  int falls = 0;                      // players that fell after contacts
  std::array<int, 3> striker_cycles{};  // play-on cycles (per team) with 0, 1, 2+ believed strikers
};

// The final score.
struct GameResult {
  std::array<int, 2> goals{};  // by side
  // Goal difference from the left team's view.
  int difference() const { return goals[0] - goals[1]; }
};

// A game between two teams.
class Game {
 public:
  // Sets up both teams, the random streams and the first kick-off.
  Game(const SimParams& params, const TeamSpec& left, const TeamSpec& right, const GameOptions& options);
  // Out of line: the strategies are held by unique_ptr.
  ~Game();

  // One cycle.
  void step();
  // True once the clock has run out.
  bool over() const { return referee_.mode == PlayMode::kGameOver; }
  // Plays to the end and returns the score.
  GameResult play();
  // The score so far.
  GameResult result() const { return {referee_.score}; }

  // True if agents take role decisions in the coming cycle.
  bool decision_cycle() const { return state_.cycle % params_.clock.role_decision_cycles == 0; }
  // The event of the last cycle (a goal, or none).
  RefereeEvent last_event() const { return last_event_; }

  const SimParams& params() const { return params_; }            // the simulator's parameters
  const Field& field() const { return field_; }                  // field geometry
  const GameState& state() const { return state_; }              // true physical state
  const RefereeState& referee() const { return referee_; }       // play mode, score, counters
  const WorldModel& world_model(int g) const { return models_[g]; }   // agent g's beliefs
  const AgentControl& control(int g) const { return controls_[g]; }  // agent g's role and intent
  // Agent g holds field role `role` from the next cycle on, without waiting for its next decision.
  void assign_field_role(int g, Role role) { controls_[g].field_role = role; }
  const TeamSpec& team(Side s) const { return teams_[side_index(s)]; }  // a team's preset
  RoleStrategy& strategy(Side s) { return *strategies_[side_index(s)]; }  // a team's role strategy
  const GameStats& stats() const { return stats_; }              // counters
  std::uint64_t trace_hash() const { return hash_; }             // hash of every cycle's state (if enabled)
  const Formation& formation() const { return formation_; }      // target computation
  // The role `strategy` would give agent g now, from g's own beliefs (Behavior::advise).
  Role advised_role(int g, RoleStrategy& strategy) const;
  // Scenario set-up for tests and tools: the true state and the referee may be edited between cycles.
  GameState& mutable_state() { return state_; }
  RefereeState& mutable_referee() { return referee_; }
  WorldModel& mutable_world_model(int g) { return models_[g]; }

 private:
  // The stages of step(), in order (see soccer/README.md, "One cycle").
  void perceive();
  void communicate();
  void decide();
  void move_bodies();
  void collide_players();
  void play_ball();
  void collide_ball();
  void count_strikers();
  void reset_world_models();
  void fold_hash();
  void touch(int g);

  // Constants and the components built from them.
  SimParams params_;
  Field field_;
  BallPhysics ball_physics_;
  Gait gait_;
  Perception perception_;
  Skills skills_;
  Formation formation_;
  StrikerCost striker_cost_;
  Behavior behavior_;
  Referee referee_rules_;
  GameOptions options_;

  // Teams, state, beliefs, intents and random streams; all fixed-size.
  std::array<TeamSpec, 2> teams_;
  std::array<std::unique_ptr<RoleStrategy>, 2> strategies_;
  GameState state_;
  RefereeState referee_;
  RefereeEvent last_event_ = RefereeEvent::kNone;
  std::array<WorldModel, kMaxPlayers> models_{};
  std::array<AgentControl, kMaxPlayers> controls_{};
  std::array<BodyCommand, kMaxPlayers> commands_{};
  std::array<Rng, kMaxPlayers> perception_rng_;
  std::array<Rng, kMaxPlayers> skill_rng_;
  Rng physics_rng_;
  std::array<bool, kMaxPlayers> save_attempted_{};  // the ball inside this goalie's reach was already saved or missed
  std::array<bool, kMaxPlayers> touched_{};     // touched the ball this cycle
  GameStats stats_;
  std::uint64_t hash_ = 1469598103934665603ull;
};

// The random stream of (seed, game, subsystem name, k): what every consumer of randomness uses.
Rng game_stream(std::uint64_t seed, std::uint64_t game_index, const char* name, std::uint64_t k);

}  // namespace horde::soccer
