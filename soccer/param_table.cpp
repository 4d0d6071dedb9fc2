#include "soccer/param_table.h"

#include <sstream>
#include <stdexcept>

namespace horde::soccer {
namespace {

using Kind = ParamEntry::Kind;

ParamEntry real(std::string path, double& field, double lo, double hi) {
  return {std::move(path), Kind::kDouble, &field, lo, hi};
}
ParamEntry integer(std::string path, int& field, double lo, double hi) {
  return {std::move(path), Kind::kInt, &field, lo, hi};
}
ParamEntry flag(std::string path, bool& field) { return {std::move(path), Kind::kBool, &field, 0, 1}; }

void require_less_equal(const char* a_name, double a, const char* b_name, double b) {
  if (!(a <= b)) {
    std::ostringstream msg;
    msg << a_name << " = " << a << " must not exceed " << b_name << " = " << b;
    throw std::invalid_argument(msg.str());
  }
}

}  // namespace

std::vector<ParamEntry> param_table(SimParams& p) {
  constexpr double kBig = 1e9;
  return {
      real("clock.cycle_seconds", p.clock.cycle_seconds, 0.001, 1),
      integer("clock.vision_period_cycles", p.clock.vision_period_cycles, 1, 1000),
      integer("clock.role_decision_cycles", p.clock.role_decision_cycles, 1, 100000),
      integer("clock.game_cycles", p.clock.game_cycles, 1, 100000000),

      real("field.length", p.field.length, 4, 200),
      real("field.width", p.field.width, 4, 200),
      real("field.goal_width", p.field.goal_width, 0.1, 50),
      real("field.penalty_depth", p.field.penalty_depth, 0.1, 50),
      real("field.penalty_width", p.field.penalty_width, 0.1, 100),
      real("field.centre_circle_radius", p.field.centre_circle_radius, 0.1, 50),
      real("field.player_border", p.field.player_border, 0, 10),

      real("ball.radius", p.ball.radius, 0.001, 1),
      real("ball.roll_tau", p.ball.roll_tau, 0.01, 100),
      real("ball.stop_speed", p.ball.stop_speed, 0, 10),
      real("ball.player_restitution", p.ball.player_restitution, 0, 1),

      real("player.radius", p.player.radius, 0.01, 2),
      real("player.forward_speed", p.player.forward_speed, 0.01, 10),
      real("player.side_speed", p.player.side_speed, 0.01, 10),
      real("player.back_speed", p.player.back_speed, 0.01, 10),
      real("player.turn_rate", p.player.turn_rate, 0.01, 100),
      real("player.full_speed_angle_deg", p.player.full_speed_angle_deg, 0, 90),
      real("player.velocity_tau", p.player.velocity_tau, 0.001, 100),
      real("player.fall_closing_speed", p.player.fall_closing_speed, 0, 100),
      real("player.fall_probability", p.player.fall_probability, 0, 1),
      real("player.getup_min_seconds", p.player.getup_min_seconds, 0, 60),
      real("player.getup_max_seconds", p.player.getup_max_seconds, 0, 60),

      real("skills.dribble_reach", p.skills.dribble_reach, 0.01, 5),
      real("skills.dribble_cone_deg", p.skills.dribble_cone_deg, 0, 180),
      real("skills.dribble_noise_deg", p.skills.dribble_noise_deg, 0, 180),
      real("skills.dribble_max_speed", p.skills.dribble_max_speed, 0.01, 10),
      real("skills.dribble_push_gain", p.skills.dribble_push_gain, 0, 10),
      real("skills.kick_reach", p.skills.kick_reach, 0.01, 5),
      real("skills.kick_cone_deg", p.skills.kick_cone_deg, 0, 180),
      integer("skills.kick_align_cycles", p.skills.kick_align_cycles, 0, 10000),
      real("skills.kick_distance_noise", p.skills.kick_distance_noise, 0, 2),
      real("skills.kick_angle_noise_deg", p.skills.kick_angle_noise_deg, 0, 180),
      real("skills.kick_max_distance", p.skills.kick_max_distance, 0.1, 100),
      real("skills.kick_min_distance", p.skills.kick_min_distance, 0, 100),
      real("skills.goalie_reach", p.skills.goalie_reach, 0, 5),
      real("skills.save_probability_slow", p.skills.save_probability_slow, 0, 1),
      real("skills.save_probability_fast", p.skills.save_probability_fast, 0, 1),
      real("skills.save_speed_slow", p.skills.save_speed_slow, 0, 100),
      real("skills.save_speed_fast", p.skills.save_speed_fast, 0, 100),

      {"perception.mode", Kind::kPerceptionMode, &p.perception.mode, 0, 0},
      real("perception.view_cone_deg", p.perception.view_cone_deg, 1, 360),
      real("perception.head_pan_limit_deg", p.perception.head_pan_limit_deg, 0, 180),
      real("perception.head_scan_amplitude_deg", p.perception.head_scan_amplitude_deg, 0, 180),
      real("perception.head_scan_period_seconds", p.perception.head_scan_period_seconds, 0.01, 1000),
      real("perception.raw_distance_noise", p.perception.raw_distance_noise, 0, 1),
      real("perception.raw_angle_noise_deg", p.perception.raw_angle_noise_deg, 0, 90),
      real("perception.pose_error_sd", p.perception.pose_error_sd, 0, 10),
      real("perception.heading_error_sd_deg", p.perception.heading_error_sd_deg, 0, 90),
      real("perception.pose_error_correlation", p.perception.pose_error_correlation, 0, 0.9999),
      real("perception.ball_velocity_gain", p.perception.ball_velocity_gain, 0, 1),
      real("perception.ball_shared_after_seconds", p.perception.ball_shared_after_seconds, 0, kBig),

      integer("communication.max_message_chars", p.communication.max_message_chars, 20, 20),
      integer("communication.hear_period_cycles", p.communication.hear_period_cycles, 1, 1000),
      real("communication.message_timeout_seconds", p.communication.message_timeout_seconds, 0.01, kBig),

      real("referee.goal_pause_seconds", p.referee.goal_pause_seconds, 0, 600),
      real("referee.free_kick_distance", p.referee.free_kick_distance, 0, 50),
      real("referee.drop_ball_seconds", p.referee.drop_ball_seconds, 0.1, 6000),
      real("referee.crowding_opponent_radius", p.referee.crowding_opponent_radius, 0, 50),
      real("referee.crowding_second_radius", p.referee.crowding_second_radius, 0, 50),
      real("referee.crowding_third_radius", p.referee.crowding_third_radius, 0, 50),
      flag("referee.kickoff_direct_goal_allowed", p.referee.kickoff_direct_goal_allowed),

      real("formation.forward_offset", p.formation.forward_offset, 0, 50),
      real("formation.extended_offset", p.formation.extended_offset, 0, 50),
      real("formation.stopper_back", p.formation.stopper_back, 0, 50),
      real("formation.block_distance", p.formation.block_distance, 0, 50),
      real("formation.wing_depth_max", p.formation.wing_depth_max, 0, 100),
      real("formation.wing_depth_factor", p.formation.wing_depth_factor, 0, 1),
      real("formation.back_depth_max", p.formation.back_depth_max, 0, 100),
      real("formation.back_depth_factor", p.formation.back_depth_factor, 0, 1),
      real("formation.wing_width_near", p.formation.wing_width_near, 0, 50),
      real("formation.wing_width_far", p.formation.wing_width_far, 0, 50),
      real("formation.back_width_near", p.formation.back_width_near, 0, 50),
      real("formation.back_width_far", p.formation.back_width_far, 0, 50),
      real("formation.spread_distance", p.formation.spread_distance, 0.1, 500),
      real("formation.field_margin", p.formation.field_margin, 0, 5),
      real("formation.goal_line_margin", p.formation.goal_line_margin, 0, 10),
      real("formation.conflict_radius", p.formation.conflict_radius, 0, 20),
      real("formation.conflict_offset", p.formation.conflict_offset, 0, 20),
      real("formation.goalie_distance", p.formation.goalie_distance, 0, 10),
      real("formation.goalie_striker_margin", p.formation.goalie_striker_margin, 0, 10),

      real("striker.turn_seconds_per_rad", p.striker.turn_seconds_per_rad, 0, 100),
      real("striker.fallen_penalty_seconds", p.striker.fallen_penalty_seconds, 0, 100),
      real("striker.wrong_side_penalty_seconds", p.striker.wrong_side_penalty_seconds, 0, 100),
      real("striker.opponent_radius", p.striker.opponent_radius, 0, 50),
      real("striker.opponent_penalty_seconds", p.striker.opponent_penalty_seconds, 0, 100),
      real("striker.hysteresis_seconds", p.striker.hysteresis_seconds, 0, 100),

      real("reward.cycle_penalty", p.reward.cycle_penalty, 0, kBig),
      real("reward.crowd_radius", p.reward.crowd_radius, 0, 100),
      real("reward.crowd_penalty", p.reward.crowd_penalty, 0, kBig),
      real("reward.goal_reward", p.reward.goal_reward, 0, kBig),
  };
}

void validate_relations(const SimParams& p) {
  require_less_equal("player.getup_min_seconds", p.player.getup_min_seconds, "player.getup_max_seconds",
                     p.player.getup_max_seconds);
  require_less_equal("skills.kick_min_distance", p.skills.kick_min_distance, "skills.kick_max_distance",
                     p.skills.kick_max_distance);
  require_less_equal("skills.save_speed_slow", p.skills.save_speed_slow, "skills.save_speed_fast",
                     p.skills.save_speed_fast);
  require_less_equal("field.goal_width", p.field.goal_width, "field.width", p.field.width);
  require_less_equal("field.penalty_width", p.field.penalty_width, "field.width", p.field.width);
  require_less_equal("field.penalty_depth", p.field.penalty_depth, "field.length / 2", p.field.length / 2);
  // A ball touching the body must be reachable by both skills.
  const double touching = p.player.radius + p.ball.radius;
  require_less_equal("player.radius + ball.radius", touching, "skills.dribble_reach", p.skills.dribble_reach);
  require_less_equal("player.radius + ball.radius", touching, "skills.kick_reach", p.skills.kick_reach);
}

}  // namespace horde::soccer
