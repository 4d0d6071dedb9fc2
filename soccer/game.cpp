#include "soccer/game.h"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "soccer/game_log.h"
#include "soccer/message.h"

namespace horde::soccer {
namespace {

constexpr Side kSides[2] = {Side::kLeft, Side::kRight};

void fnv(std::uint64_t& h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
}

}  // namespace

Rng game_stream(std::uint64_t seed, std::uint64_t game_index, const char* name, std::uint64_t k) {
  return Rng::stream(mix64(seed) ^ mix64(game_index * 0x9e3779b97f4a7c15ull + 0x5851f42d4c957f2dull), name, k);
}

Game::Game(const SimParams& params, const TeamSpec& left, const TeamSpec& right, const GameOptions& options)
    : params_(params),
      field_(params.field),
      ball_physics_(params.ball, params.clock.cycle_seconds),
      gait_(params.player, params.clock.cycle_seconds),
      perception_(params, ball_physics_),
      skills_(params, ball_physics_),
      formation_(params.formation, field_),
      striker_cost_(params.striker, params.player),
      behavior_(params, field_, formation_, skills_, striker_cost_),
      referee_rules_(params, field_),
      options_(options),
      teams_{left, right},
      physics_rng_(game_stream(options.seed, options.game_index, "soccer.physics", 0)) {
  if (options.team_size < 1 || options.team_size > kMaxTeamSize)
    throw std::invalid_argument("Game: team_size = " + std::to_string(options.team_size) + ": expected 1..11");
  if (options.log_every < 1) throw std::invalid_argument("Game: log_every must be >= 1");
  for (int s = 0; s < 2; ++s) strategies_[s] = make_role_strategy(teams_[s].role_strategy);
  for (int g = 0; g < kMaxPlayers; ++g) {
    perception_rng_[g] = game_stream(options.seed, options.game_index, "soccer.perception", g);
    skill_rng_[g] = game_stream(options.seed, options.game_index, "soccer.skills", g);
  }
  state_.team_size = options.team_size;
  Rng toss = game_stream(options.seed, options.game_index, "soccer.referee", 0);
  const Side first = options.first_kickoff == 0   ? Side::kLeft
                     : options.first_kickoff == 1 ? Side::kRight
                                                  : (toss.bernoulli(0.5) ? Side::kLeft : Side::kRight);
  referee_rules_.kick_off(state_, referee_, first);
  reset_world_models();
  if (options_.log) options_.log->begin(*this);
}

Game::~Game() = default;

void Game::reset_world_models() {
  for (Side s : kSides) {
    for (int k = 0; k < state_.team_size; ++k) {
      const int g = player_index(s, k);
      WorldModel& wm = models_[g];
      perception_.reset(state_, g, wm, perception_rng_[g]);
      // Agents beam themselves at kick-off, so each knows where its teammates start.
      for (int j = 0; j < state_.team_size; ++j) {
        wm.mates[j].pos = to_team_frame(s, state_.body(s, j).pos);
        wm.mates[j].pos_cycle = state_.cycle;
      }
      AgentControl& ctl = controls_[g];
      ctl.kick_cycles_left = 0;
      ctl.was_striker = true;  // forces a role decision on the first cycle
    }
  }
}

void Game::perceive() {
  const bool vision = perception_.is_vision_cycle(state_.cycle);
  for (Side s : kSides) {
    for (int k = 0; k < state_.team_size; ++k) {
      const int g = player_index(s, k);
      perception_.predict(state_, g, models_[g]);
      if (vision) {
        perception_.aim_head(state_.cycle, g, models_[g]);
        perception_.see(state_, g, models_[g], perception_rng_[g]);
      }
    }
  }
}

void Game::communicate() {
  for (Side s : kSides) {
    GameView view{&state_, &referee_};
    // The goalie's cost is never used (it has its own striker role, GKSK).
    for (int k = state_.team_size >= 2 ? 1 : 0; k < state_.team_size; ++k) {
      const int g = player_index(s, k);
      controls_[g].own_cost = behavior_.striker_cost(view, g, models_[g], teams_[side_index(s)]);
    }
    const int speaker = speaker_at(state_.cycle, state_.team_size, params_.communication.hear_period_cycles);
    if (speaker == 0 || state_.team_size == 1) continue;
    const int g = player_index(s, speaker - 1);
    const WorldModel& wm = models_[g];
    Message m;
    m.sender = speaker;
    m.self_pos = wm.self_pos;
    m.heading = wm.self_heading;
    m.fallen = state_.bodies[g].fallen();
    m.ball = wm.ball.pos;
    m.ball_age_cycles = wm.ball_age_cycles(state_.cycle);
    m.striker_cost = controls_[g].own_cost;
    // Through the 20-character channel and back: listeners get exactly what fits in a say.
    Message heard;
    if (!decode_message(encode_message(m).view(), heard)) continue;
    const int lost_after = static_cast<int>(std::lround(params_.perception.ball_shared_after_seconds / params_.clock.cycle_seconds));
    for (int j = 0; j < state_.team_size; ++j) {
      if (j == speaker - 1) continue;
      WorldModel& listener = models_[player_index(s, j)];
      TeammateBelief& t = listener.mates[speaker - 1];
      t.pos = heard.self_pos;
      t.heading = heard.heading;
      t.pos_cycle = state_.cycle;
      t.fallen = heard.fallen;
      t.striker_cost = heard.striker_cost;
      t.heard_cycle = state_.cycle;
      t.ball = heard.ball;
      t.ball_cycle = state_.cycle - heard.ball_age_cycles;
      if (listener.ball_age_cycles(state_.cycle) > lost_after && t.ball_cycle > listener.ball.seen_cycle) {
        listener.ball.pos = heard.ball;
        listener.ball.vel = {};
        listener.ball.seen_cycle = t.ball_cycle;
      }
    }
  }
}

void Game::decide() {
  const bool decision = decision_cycle();
  GameView view{&state_, &referee_};
  for (Side s : kSides) {
    TeamView team{s, &teams_[side_index(s)], strategies_[side_index(s)].get()};
    for (int k = 0; k < state_.team_size; ++k) {
      const int g = player_index(s, k);
      commands_[g] = behavior_.act(view, team, g, models_[g], controls_[g], decision);
    }
  }
}

void Game::move_bodies() {
  const double hx = field_.half_length + params_.field.player_border;
  const double hy = field_.half_width + params_.field.player_border;
  for (Side s : kSides) {
    for (int k = 0; k < state_.team_size; ++k) {
      const int g = player_index(s, k);
      PlayerBody& b = state_.bodies[g];
      gait_.step(b, commands_[g]);
      b.pos.x = clamp(b.pos.x, -hx, hx);
      b.pos.y = clamp(b.pos.y, -hy, hy);
    }
  }
}

void Game::collide_players() {
  const double r = params_.player.radius;
  const double min_d2 = 4 * r * r;
  const int n = state_.team_size;
  const int getup_min = static_cast<int>(std::lround(params_.player.getup_min_seconds / params_.clock.cycle_seconds));
  const int getup_max = static_cast<int>(std::lround(params_.player.getup_max_seconds / params_.clock.cycle_seconds));
  int ids[kMaxPlayers];
  int m = 0;
  for (Side s : kSides)
    for (int k = 0; k < n; ++k) ids[m++] = player_index(s, k);
  for (int a = 0; a < m; ++a) {
    PlayerBody& p = state_.bodies[ids[a]];
    for (int b = a + 1; b < m; ++b) {
      PlayerBody& q = state_.bodies[ids[b]];
      const Vec2 d = q.pos - p.pos;
      const double d2 = norm2(d);
      if (d2 >= min_d2) continue;
      const double dist = std::sqrt(d2);
      const Vec2 normal = dist > 1e-9 ? d / dist : Vec2{1, 0};
      const double overlap = 2 * r - dist;
      p.pos -= normal * (overlap / 2);
      q.pos += normal * (overlap / 2);
      const double closing = dot(p.vel - q.vel, normal);
      if (closing <= 0) continue;
      if (closing > params_.player.fall_closing_speed) {
        for (PlayerBody* body : {&p, &q}) {
          if (!body->fallen() && physics_rng_.bernoulli(params_.player.fall_probability)) {
            body->fallen_cycles = getup_min + static_cast<int>(physics_rng_.below(getup_max - getup_min + 1));
            ++stats_.falls;
          }
        }
      }
      p.vel -= normal * (closing / 2);
      q.vel += normal * (closing / 2);
    }
  }
}

void Game::touch(int g) { touched_[g] = true; }

void Game::play_ball() {
  if (referee_.mode == PlayMode::kGoalPause || referee_.mode == PlayMode::kGameOver) return;
  for (Side s : kSides) {
    for (int k = 0; k < state_.team_size; ++k) {
      const int g = player_index(s, k);
      AgentControl& ctl = controls_[g];
      const PlayerBody& body = state_.bodies[g];
      if (ctl.kick_now) {
        const double relative = ctl.kick_dir - models_[g].self_heading;
        if (skills_.kick(body, state_.ball, relative, ctl.kick_distance, skill_rng_[g])) {
          ++stats_.kicks[side_index(s)];
          touch(g);
        }
      } else if (ctl.dribbling && skills_.dribble_push(body, state_.ball, skill_rng_[g])) {
        touch(g);
      }
    }
  }
}

void Game::collide_ball() {
  Ball& ball = state_.ball;
  const double contact = params_.player.radius + params_.ball.radius;
  const double reach = params_.skills.goalie_reach;
  const double e = params_.ball.player_restitution;
  for (Side s : kSides) {
    for (int k = 0; k < state_.team_size; ++k) {
      const int g = player_index(s, k);
      const PlayerBody& body = state_.bodies[g];
      const Vec2 d = ball.pos - body.pos;
      const double d2 = norm2(d);
      const bool goalie = Referee::is_goalie(g, state_) && !body.fallen() &&
                          field_.in_own_penalty_area(to_team_frame(s, body.pos), 0.5);
      if (goalie) {
        if (d2 >= reach * reach) {
          save_attempted_[g] = false;
          continue;
        }
        if (save_attempted_[g]) continue;  // beaten: the ball passes through this attempt
        const Vec2 toward_goal = to_team_frame(s, ball.vel);
        const double speed = norm(ball.vel);
        if (toward_goal.x < 0 && speed > 0.3) {
          const SkillParams& sk = params_.skills;
          const double t = clamp((speed - sk.save_speed_slow) / std::max(1e-9, sk.save_speed_fast - sk.save_speed_slow), 0, 1);
          const double p_save = sk.save_probability_slow + t * (sk.save_probability_fast - sk.save_probability_slow);
          save_attempted_[g] = true;
          if (physics_rng_.bernoulli(p_save)) {
            // Parried: the ball goes back into the field, slower.
            Vec2 v = to_team_frame(s, ball.vel) * e;
            v.x = std::fabs(v.x);
            ball.vel = to_world_frame(s, v);
            ++stats_.shots_saved[side_index(s)];
            touch(g);
          }
          continue;
        }
        if (d2 >= contact * contact) continue;
      } else if (d2 >= contact * contact) {
        continue;
      }
      const double dist = std::sqrt(d2);
      const Vec2 normal = dist > 1e-9 ? d / dist : Vec2{1, 0};
      ball.pos = body.pos + normal * contact;
      const double vn = dot(ball.vel - body.vel, normal);
      if (vn < 0) ball.vel -= normal * ((1 + e) * vn);
      touch(g);
    }
  }
}

void Game::count_strikers() {
  if (referee_.mode != PlayMode::kPlayOn || state_.team_size < 2) return;
  for (Side s : kSides) {
    int strikers = 0;
    for (int k = 1; k < state_.team_size; ++k) strikers += controls_[player_index(s, k)].role == Role::kSK;
    ++stats_.striker_cycles[strikers > 2 ? 2 : strikers];
  }
}

void Game::fold_hash() {
  for (Side s : kSides) {
    for (int k = 0; k < state_.team_size; ++k) {
      const PlayerBody& b = state_.body(s, k);
      fnv(hash_, &b.pos, sizeof b.pos);
      fnv(hash_, &b.heading, sizeof b.heading);
      fnv(hash_, &b.fallen_cycles, sizeof b.fallen_cycles);
    }
  }
  fnv(hash_, &state_.ball.pos, sizeof state_.ball.pos);
  fnv(hash_, &state_.ball.vel, sizeof state_.ball.vel);
  const unsigned char mode = static_cast<unsigned char>(referee_.mode);
  fnv(hash_, &mode, 1);
  fnv(hash_, referee_.score.data(), sizeof(int) * 2);
}

void Game::step() {
  if (over()) return;
  perceive();
  communicate();
  decide();
  move_bodies();
  collide_players();
  touched_.fill(false);
  play_ball();
  ball_physics_.roll(state_.ball);
  collide_ball();
  for (int g = 0; g < kMaxPlayers; ++g)
    if (touched_[g]) referee_rules_.on_touch(referee_, g, state_);
  const PlayMode before = referee_.mode;
  last_event_ = referee_rules_.judge(state_, referee_);
  if (before == PlayMode::kGoalPause && referee_.mode == PlayMode::kKickOff) reset_world_models();
  referee_rules_.enforce(state_, referee_);
  count_strikers();
  ++state_.cycle;
  if (state_.cycle >= params_.clock.game_cycles) referee_.mode = PlayMode::kGameOver;
  if (options_.hash_trace) fold_hash();
  if (options_.log && (state_.cycle % options_.log_every == 0 || over())) options_.log->record(*this);
}

Role Game::advised_role(int g, RoleStrategy& strategy) const {
  const GameView view{&state_, &referee_};
  return behavior_.advise(view, g, models_[g], controls_[g], strategy);
}

GameResult Game::play() {
  while (!over()) step();
  return result();
}

}  // namespace horde::soccer
