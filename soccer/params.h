// Every number of the simulator (SOCCER.md), grouped by concept. The defaults here are the
// defaults of SOCCER.md and of configs/soccer/sim.yaml; [A] marks an assumption (see README).
#pragma once

#include <string>

namespace horde::soccer {

// Simulation clock and decision periods.
struct ClockParams {
  double cycle_seconds = 0.02;     // one server cycle [S]
  int vision_period_cycles = 3;    // a vision update every 60 ms [S]
  int role_decision_cycles = 100;  // role decisions every 2 s (paper)
  int game_cycles = 30000;         // 2 x 300 s, no side swap [S]
};

// Field geometry and goal.
struct FieldParams {
  double length = 30.0;                // x extent [S]
  double width = 20.0;                 // y extent [S]
  double goal_width = 2.1;             // [S]
  double penalty_depth = 1.8;          // penalty area along x [S]
  double penalty_width = 6.0;          // penalty area along y [S]
  double centre_circle_radius = 2.0;   // [S]
  double player_border = 1.0;          // how far players may walk beyond the lines [A]
};

// Ball physics.
struct BallParams {
  double radius = 0.042;             // [S]
  double roll_tau = 0.95;            // v <- v exp(-dt/tau): rolls ~ tau * v0 metres
  double stop_speed = 0.02;          // below this the ball stops
  double player_restitution = 0.5;   // bounce off a player's disc [A]
};

// NAO-like bodies and walking.
struct PlayerParams {
  double radius = 0.2;                 // body disc [A]
  double forward_speed = 0.70;         // fast 2012 walk [S]
  double side_speed = 0.40;            // sideways [A]
  double back_speed = 0.40;            // backwards [A]
  double turn_rate = 1.5;              // rad/s [A]
  double full_speed_angle_deg = 15.0;  // full speed only this close to the heading [S-ish]
  double velocity_tau = 0.66;          // first-order velocity response [A]
  double fall_closing_speed = 0.2;     // contact faster than this may topple both [A]
  double fall_probability = 0.25;      // each player falls with this probability [A]
  double getup_min_seconds = 2.0;      // getting up takes uniform [min, max] [A]
  double getup_max_seconds = 3.0;      // [A]
};

// Dribble, kick and goalie skills.
struct SkillParams {
  double dribble_reach = 0.30;          // ball centre within this of the body centre [A]
  double dribble_cone_deg = 30.0;       // ... and within this of the heading [A]
  double dribble_noise_deg = 8.0;       // direction noise per push [A]
  double dribble_max_speed = 0.6;       // walking speed while dribbling [A]
  double dribble_push_gain = 1.4;       // ball speed = gain * walking speed after a push [A]
  double kick_reach = 0.44;             // ball centre within this of the body centre [S]
  double kick_cone_deg = 40.0;          // ... and within this of the heading [A]
  int kick_align_cycles = 20;           // standing still to align before the kick [A]
  double kick_distance_noise = 0.10;    // relative sd of the roll distance [A]
  double kick_angle_noise_deg = 6.0;    // sd of the direction [A]
  double kick_max_distance = 8.0;       // [A]
  double kick_min_distance = 1.0;       // weakest kick [A]
  double goalie_reach = 0.6;            // a goalie can stop balls this close to its centre [A]
  double save_probability_slow = 0.9;   // save probability for slow balls [A]
  double save_probability_fast = 0.5;   // ... and for fast balls [A]
  double save_speed_slow = 1.0;         // m/s at or below which the slow probability holds [A]
  double save_speed_fast = 6.0;         // m/s at or above which the fast probability holds [A]
};

// How an agent sees the world.
enum class PerceptionMode { kRealistic, kNoiselessCone, kFullState };

// Vision, self-localisation and the world-model filter.
struct PerceptionParams {
  // Which of the three perception modes.
  PerceptionMode mode = PerceptionMode::kRealistic;
  double view_cone_deg = 120.0;          // full opening angle around the gaze [S]
  double head_pan_limit_deg = 119.0;     // NAO head yaw range [S]
  double head_scan_amplitude_deg = 45.0; // head sweeps around the ball direction [A]
  double head_scan_period_seconds = 4.0; // [A]
  double raw_distance_noise = 0.01;      // relative sd of seen distances ("tiny") [S]
  double raw_angle_noise_deg = 0.2;      // sd of seen bearings [S]
  double pose_error_sd = 0.10;           // stationary sd of the AR(1) self-localisation error, m [A]
  double heading_error_sd_deg = 2.0;     // ... and of the heading error [A]
  double pose_error_correlation = 0.95;  // AR(1) coefficient per vision update [A]
  double ball_velocity_gain = 0.5;       // weight of a new velocity measurement in the ball filter [A]
  double ball_shared_after_seconds = 1.0;  // use a teammate's fresher ball after this long unseen [A]
};

// say/hear.
struct CommunicationParams {
  int max_message_chars = 20;          // [S]
  int hear_period_cycles = 2;          // a listener hears one teammate per 2 cycles [S]
  double message_timeout_seconds = 3;  // a teammate not heard for this long is ignored as striker [A]
};

// Referee timings and distances.
struct RefereeParams {
  double goal_pause_seconds = 3.0;        // [S]
  double free_kick_distance = 2.0;        // opponents kept this far from a set-piece ball [S]
  double drop_ball_seconds = 15.0;        // set piece untouched this long -> drop ball [S]
  double crowding_opponent_radius = 0.8;  // the rule applies while an opponent is this close [S]
  double crowding_second_radius = 0.4;    // 2nd-closest teammate within this is removed [S]
  double crowding_third_radius = 1.0;     // 3rd-closest within this is removed [S]
  bool kickoff_direct_goal_allowed = false;  // no goal straight from the kick-off taker [S]
};

// The 13-role formation (paper section 4.1).
struct FormationParams {
  double forward_offset = 2.0;           // FL/FR = b +- (0, 2) (paper)
  double extended_offset = 4.0;          // EX1L/EX1R = b +- (0, 4) (paper)
  double stopper_back = 2.0;             // ST = (x_b - 2, y_b) (paper)
  double block_distance = 1.0;           // EX1M 1 m from the closest opponent towards H [A]
  double wing_depth_max = 4.0;           // WM = b - min(4, 0.5 D) u [A]
  double wing_depth_factor = 0.5;        // [A]
  double back_depth_max = 8.0;           // BM = b - min(8, 0.75 D) u [A]
  double back_depth_factor = 0.75;       // [A]
  double wing_width_near = 5.0;          // wing spread when the ball is at the home goal [A]
  double wing_width_far = 3.0;           // ... and when it is spread_distance away or more [A]
  double back_width_near = 3.0;          // [A]
  double back_width_far = 1.5;           // [A]
  double spread_distance = 20.0;         // D at which the far widths apply [A]
  double field_margin = 0.3;             // targets kept this far inside the lines [A]
  double goal_line_margin = 0.5;         // back targets kept this far in front of the home goal line [A]
  double conflict_radius = 1.0;          // a teammate this close to my target makes a conflict (paper)
  double conflict_offset = 1.5;          // ... and I shift sideways by this much [A]
  double goalie_distance = 0.5;          // GK stands this far from the goal centre towards the ball [A]
  double goalie_striker_margin = 0.5;    // GKSK while the ball is in the penalty area grown by this [A]
};

// Striker cost (seconds to reach and play the ball) and hysteresis.
struct StrikerParams {
  double turn_seconds_per_rad = 0.67;     // 1 / turn rate [A]
  double fallen_penalty_seconds = 3.0;    // a fallen agent is 3 s slower [A]
  double wrong_side_penalty_seconds = 1.5; // ball between me and my goal costs a detour [A]
  double opponent_radius = 1.0;           // opponents this close to the ball ... [A]
  double opponent_penalty_seconds = 0.3;  // ... add this each for an agent facing them [A]
  double hysteresis_seconds = 1.0;        // bonus of the current striker [A]
};

// Pieces of the role-assignment reward (paper section 5).
struct RewardParams {
  double cycle_penalty = 0.01;     // per cycle
  double crowd_radius = 1.5;       // a teammate this close ...
  double crowd_penalty = 5.0;      // ... costs this much per decision
  double goal_reward = 100.0;      // z = +100 scored, -100 conceded
};

// All parameters of the simulator: configs/soccer/sim.yaml.
struct SimParams {
  // One section per concept, as in sim.yaml.
  ClockParams clock;
  FieldParams field;
  BallParams ball;
  PlayerParams player;
  SkillParams skills;
  PerceptionParams perception;
  CommunicationParams communication;
  RefereeParams referee;
  FormationParams formation;
  StrikerParams striker;
  RewardParams reward;
};

// Name of a perception mode as written in YAML ("realistic", "noiseless-cone", "full-state").
const char* perception_mode_name(PerceptionMode mode);

}  // namespace horde::soccer
