# Simulator parameters of the 2D RoboCup-3D stand-in (SOCCER.md of the project specs has the sources):
# a config fragment that configs/soccer/base/roles.yaml includes, so every role-assignment config
# shows where each value comes from (`horde print-config CONFIG --provenance`). The values are the
# soccer_roles environment's defaults (a test keeps them equal); edit a copy and include it, or
# override single keys. Keys are those of soccer/param_table.cpp, checked like any config key.
# [S] = from rcssserver3d 0.6.6-0.6.7 or the teams' code, [A] = assumption (see soccer/README.md).
# Override any of them on the command line: horde run CONFIG environment.sim.ball.roll_tau=0.9

environment:
  sim:
    clock:
      cycle_seconds: 0.02  # one server cycle [S]
      vision_period_cycles: 3  # a vision update every 60 ms [S]
      role_decision_cycles: 100  # role decisions every 2 s (paper)
      game_cycles: 30000  # 2 x 300 s, no side swap [S]

    field:
      length: 30.0  # x extent [S]
      width: 20.0  # y extent [S]
      goal_width: 2.1  # [S]
      penalty_depth: 1.8  # penalty area along x [S]
      penalty_width: 6.0  # penalty area along y [S]
      centre_circle_radius: 2.0  # [S]
      player_border: 1.0  # how far players may walk beyond the lines [A]

    ball:
      radius: 0.042  # [S]
      roll_tau: 0.95  # v <- v exp(-dt/tau): rolls ~ tau * v0 metres
      stop_speed: 0.02  # below this the ball stops
      player_restitution: 0.5  # bounce off a player's disc [A]

    player:
      radius: 0.2  # body disc [A]
      forward_speed: 0.70  # fast 2012 walk [S]
      side_speed: 0.40  # sideways [A]
      back_speed: 0.40  # backwards [A]
      turn_rate: 1.5  # rad/s [A]
      full_speed_angle_deg: 15.0  # full speed only this close to the heading [S-ish]
      velocity_tau: 0.66  # first-order velocity response [A]
      fall_closing_speed: 0.2  # contact faster than this may topple both [A]
      fall_probability: 0.25  # each player falls with this probability [A]
      getup_min_seconds: 2.0  # getting up takes uniform [min, max] [A]
      getup_max_seconds: 3.0  # [A]

    skills:
      dribble_reach: 0.30  # ball centre within this of the body centre [A]
      dribble_cone_deg: 30.0  # ... and within this of the heading [A]
      dribble_noise_deg: 8.0  # direction noise per push [A]
      dribble_max_speed: 0.6  # walking speed while dribbling [A]
      dribble_push_gain: 1.4  # ball speed = gain * walking speed after a push [A]
      kick_reach: 0.44  # ball centre within this of the body centre [S]
      kick_cone_deg: 40.0  # ... and within this of the heading [A]
      kick_align_cycles: 20  # standing still to align before the kick [A]
      kick_distance_noise: 0.10  # relative sd of the roll distance [A]
      kick_angle_noise_deg: 6.0  # sd of the direction [A]
      kick_max_distance: 8.0  # [A]
      kick_min_distance: 1.0  # weakest kick [A]
      goalie_reach: 0.6  # a goalie can stop balls this close to its centre [A]
      save_probability_slow: 0.9  # save probability for slow balls [A]
      save_probability_fast: 0.5  # ... and for fast balls [A]
      save_speed_slow: 1.0  # m/s at or below which the slow probability holds [A]
      save_speed_fast: 6.0  # m/s at or above which the fast probability holds [A]

    perception:
      mode: realistic
      view_cone_deg: 120.0  # full opening angle around the gaze [S]
      head_pan_limit_deg: 119.0  # NAO head yaw range [S]
      head_scan_amplitude_deg: 45.0  # head sweeps around the ball direction [A]
      head_scan_period_seconds: 4.0  # [A]
      raw_distance_noise: 0.01  # relative sd of seen distances ("tiny") [S]
      raw_angle_noise_deg: 0.2  # sd of seen bearings [S]
      pose_error_sd: 0.10  # stationary sd of the AR(1) self-localisation error, m [A]
      heading_error_sd_deg: 2.0  # ... and of the heading error [A]
      pose_error_correlation: 0.95  # AR(1) coefficient per vision update [A]
      ball_velocity_gain: 0.5  # weight of a new velocity measurement in the ball filter [A]
      ball_shared_after_seconds: 1.0  # use a teammate's fresher ball after this long unseen [A]

    communication:
      max_message_chars: 20  # [S]
      hear_period_cycles: 2  # a listener hears one teammate per 2 cycles [S]
      message_timeout_seconds: 3.0  # a teammate not heard for this long is ignored as striker [A]

    referee:
      goal_pause_seconds: 3.0  # [S]
      free_kick_distance: 2.0  # opponents kept this far from a set-piece ball [S]
      drop_ball_seconds: 15.0  # set piece untouched this long -> drop ball [S]
      crowding_opponent_radius: 0.8  # the rule applies while an opponent is this close [S]
      crowding_second_radius: 0.4  # 2nd-closest teammate within this is removed [S]
      crowding_third_radius: 1.0  # 3rd-closest within this is removed [S]
      kickoff_direct_goal_allowed: false  # no goal straight from the kick-off taker [S]

    formation:
      forward_offset: 2.0  # FL/FR = b +- (0, 2) (paper)
      extended_offset: 4.0  # EX1L/EX1R = b +- (0, 4) (paper)
      stopper_back: 2.0  # ST = (x_b - 2, y_b) (paper)
      block_distance: 1.0  # EX1M 1 m from the closest opponent towards H [A]
      wing_depth_max: 4.0  # WM = b - min(4, 0.5 D) u [A]
      wing_depth_factor: 0.5  # [A]
      back_depth_max: 8.0  # BM = b - min(8, 0.75 D) u [A]
      back_depth_factor: 0.75  # [A]
      wing_width_near: 5.0  # wing spread when the ball is at the home goal [A]
      wing_width_far: 3.0  # ... and when it is spread_distance away or more [A]
      back_width_near: 3.0  # [A]
      back_width_far: 1.5  # [A]
      spread_distance: 20.0  # D at which the far widths apply [A]
      field_margin: 0.3  # targets kept this far inside the lines [A]
      goal_line_margin: 0.5  # back targets kept this far in front of the home goal line [A]
      conflict_radius: 1.0  # a teammate this close to my target makes a conflict (paper)
      conflict_offset: 1.5  # ... and I shift sideways by this much [A]
      goalie_distance: 0.5  # GK stands this far from the goal centre towards the ball [A]
      goalie_striker_margin: 0.5  # GKSK while the ball is in the penalty area grown by this [A]

    striker:
      turn_seconds_per_rad: 0.67  # 1 / turn rate [A]
      fallen_penalty_seconds: 3.0  # a fallen agent is 3 s slower [A]
      wrong_side_penalty_seconds: 1.5  # ball between me and my goal costs a detour [A]
      opponent_radius: 1.0  # opponents this close to the ball ... [A]
      opponent_penalty_seconds: 0.3  # ... add this each for an agent facing them [A]
      hysteresis_seconds: 1.0  # bonus of the current striker [A]

    reward:
      cycle_penalty: 0.01  # per cycle
      crowd_radius: 1.5  # a teammate this close ...
      crowd_penalty: 5.0  # ... costs this much per decision
      goal_reward: 100.0  # z = +100 scored, -100 conceded
