#pragma once
// ServerParams, PlayerParams, PlayerType: every rcssserver 19 parameter by its rcssserver name,
// with rcssserver 19.0.0's default (taken from a real server's (server_param ...) message;
// the recorded run's non-default options auto_mode, synch_mode, nr_extra_halfs,
// penalty_shoot_outs and the log dirs were set back to serverparam.cpp's defaults).
// The X-macro lists are the single table that parsing, serializing, the server's
// `server::name=value` options and --help are generated from. Order = rcssserver's (alphabetical
// for server_param/player_param, the message order for player_type).

#include <string>
#include <string_view>

namespace unison {

// X(type, rcssserver_name, default)
#define UNISON_SERVER_PARAMS(X) \
  X(double, audio_cut_dist, 50.0) \
  X(bool, auto_mode, false) \
  X(double, back_dash_rate, 0.7) \
  X(bool, back_passes, true) \
  X(double, ball_accel_max, 2.7) \
  X(double, ball_decay, 0.94) \
  X(double, ball_rand, 0.05) \
  X(double, ball_size, 0.085) \
  X(double, ball_speed_max, 3.0) \
  X(double, ball_stuck_area, 3.0) \
  X(double, ball_weight, 0.2) \
  X(int, catch_ban_cycle, 5) \
  X(double, catch_probability, 1.0) \
  X(double, catchable_area_l, 1.2) \
  X(double, catchable_area_w, 1.0) \
  X(double, ckick_margin, 1.0) \
  X(int, clang_advice_win, 1) \
  X(int, clang_define_win, 1) \
  X(int, clang_del_win, 1) \
  X(int, clang_info_win, 1) \
  X(int, clang_mess_delay, 50) \
  X(int, clang_mess_per_cycle, 1) \
  X(int, clang_meta_win, 1) \
  X(int, clang_rule_win, 1) \
  X(int, clang_win_size, 300) \
  X(bool, coach, false) \
  X(int, coach_port, 6001) \
  X(bool, coach_w_referee, false) \
  X(int, connect_wait, 300) \
  X(double, control_radius, 2.0) \
  X(double, dash_angle_step, 1.0) \
  X(double, dash_power_rate, 0.006) \
  X(int, drop_ball_time, 100) \
  X(double, effort_dec, 0.005) \
  X(double, effort_dec_thr, 0.3) \
  X(double, effort_inc, 0.01) \
  X(double, effort_inc_thr, 0.6) \
  X(double, effort_init, 1.0) \
  X(double, effort_min, 0.6) \
  X(int, extra_half_time, 100) \
  X(double, extra_stamina, 50.0) \
  X(std::string, fixed_teamname_l, "") \
  X(std::string, fixed_teamname_r, "") \
  X(bool, forbid_kick_off_offside, true) \
  X(int, foul_cycles, 5) \
  X(double, foul_detect_probability, 0.5) \
  X(double, foul_exponent, 10.0) \
  X(bool, free_kick_faults, true) \
  X(int, freeform_send_period, 20) \
  X(int, freeform_wait_period, 600) \
  X(bool, fullstate_l, false) \
  X(bool, fullstate_r, false) \
  X(int, game_log_compression, 0) \
  X(bool, game_log_dated, true) \
  X(std::string, game_log_dir, "./") \
  X(bool, game_log_fixed, false) \
  X(std::string, game_log_fixed_name, "rcssserver") \
  X(int, game_log_version, 6) \
  X(bool, game_logging, true) \
  X(int, game_over_wait, 100) \
  X(double, goal_width, 14.02) \
  X(int, goalie_max_moves, 2) \
  X(bool, golden_goal, false) \
  X(int, half_time, 300) \
  X(int, hear_decay, 1) \
  X(int, hear_inc, 1) \
  X(int, hear_max, 1) \
  X(double, illegal_defense_dist_x, 16.5) \
  X(int, illegal_defense_duration, 20) \
  X(int, illegal_defense_number, 0) \
  X(double, illegal_defense_width, 40.32) \
  X(double, inertia_moment, 5.0) \
  X(bool, keepaway, false) \
  X(int, keepaway_length, 20) \
  X(bool, keepaway_log_dated, true) \
  X(std::string, keepaway_log_dir, "./") \
  X(bool, keepaway_log_fixed, false) \
  X(std::string, keepaway_log_fixed_name, "rcssserver") \
  X(bool, keepaway_logging, true) \
  X(int, keepaway_start, -1) \
  X(int, keepaway_width, 20) \
  X(int, kick_off_wait, 100) \
  X(double, kick_power_rate, 0.027) \
  X(double, kick_rand, 0.1) \
  X(double, kick_rand_factor_l, 1.0) \
  X(double, kick_rand_factor_r, 1.0) \
  X(double, kickable_margin, 0.7) \
  X(std::string, landmark_file, "~/.rcssserver-landmark.xml") \
  X(std::string, log_date_format, "%Y%m%d%H%M%S-") \
  X(bool, log_times, false) \
  X(double, max_back_tackle_power, 0.0) \
  X(double, max_catch_angle, 90.0) \
  X(double, max_dash_angle, 180.0) \
  X(double, max_dash_power, 100.0) \
  X(int, max_goal_kicks, 3) \
  X(double, max_tackle_power, 100.0) \
  X(double, maxmoment, 180.0) \
  X(double, maxneckang, 90.0) \
  X(double, maxneckmoment, 180.0) \
  X(double, maxpower, 100.0) \
  X(double, min_catch_angle, -90.0) \
  X(double, min_dash_angle, -180.0) \
  X(double, min_dash_power, 0.0) \
  X(double, minmoment, -180.0) \
  X(double, minneckang, -90.0) \
  X(double, minneckmoment, -180.0) \
  X(double, minpower, -100.0) \
  X(int, nr_extra_halfs, 2) \
  X(int, nr_normal_halfs, 2) \
  X(double, offside_active_area_size, 2.5) \
  X(double, offside_kick_margin, 9.15) \
  X(int, olcoach_port, 6002) \
  X(bool, old_coach_hear, false) \
  X(bool, pen_allow_mult_kicks, true) \
  X(int, pen_before_setup_wait, 10) \
  X(bool, pen_coach_moves_players, true) \
  X(double, pen_dist_x, 42.5) \
  X(int, pen_max_extra_kicks, 5) \
  X(double, pen_max_goalie_dist_x, 14.0) \
  X(int, pen_nr_kicks, 5) \
  X(bool, pen_random_winner, false) \
  X(int, pen_ready_wait, 10) \
  X(int, pen_setup_wait, 70) \
  X(int, pen_taken_wait, 150) \
  X(bool, penalty_shoot_outs, true) \
  X(double, player_accel_max, 1.0) \
  X(double, player_decay, 0.4) \
  X(double, player_rand, 0.1) \
  X(double, player_size, 0.3) \
  X(double, player_speed_max, 1.05) \
  X(double, player_speed_max_min, 0.75) \
  X(double, player_weight, 60.0) \
  X(int, point_to_ban, 5) \
  X(int, point_to_duration, 20) \
  X(int, port, 6000) \
  X(double, prand_factor_l, 1.0) \
  X(double, prand_factor_r, 1.0) \
  X(bool, profile, false) \
  X(bool, proper_goal_kicks, false) \
  X(double, quantize_step, 0.1) \
  X(double, quantize_step_l, 0.01) \
  X(bool, record_messages, false) \
  X(double, recover_dec, 0.002) \
  X(double, recover_dec_thr, 0.3) \
  X(double, recover_init, 1.0) \
  X(double, recover_min, 0.5) \
  X(int, recv_step, 10) \
  X(double, red_card_probability, 0.0) \
  X(int, say_coach_cnt_max, 128) \
  X(int, say_coach_msg_size, 128) \
  X(int, say_msg_size, 10) \
  X(bool, send_comms, false) \
  X(int, send_step, 150) \
  X(int, send_vi_step, 100) \
  X(int, sense_body_step, 100) \
  X(double, side_dash_rate, 0.4) \
  X(int, simulator_step, 100) \
  X(int, slow_down_factor, 1) \
  X(double, slowness_on_top_for_left_team, 1.0) \
  X(double, slowness_on_top_for_right_team, 1.0) \
  X(double, stamina_capacity, 130600.0) \
  X(double, stamina_inc_max, 45.0) \
  X(double, stamina_max, 8000.0) \
  X(int, start_goal_l, 0) \
  X(int, start_goal_r, 0) \
  X(double, stopped_ball_vel, 0.01) \
  X(int, synch_micro_sleep, 1) \
  X(bool, synch_mode, false) \
  X(int, synch_offset, 60) \
  X(int, synch_see_offset, 0) \
  X(double, tackle_back_dist, 0.0) \
  X(int, tackle_cycles, 10) \
  X(double, tackle_dist, 2.0) \
  X(double, tackle_exponent, 6.0) \
  X(double, tackle_power_rate, 0.027) \
  X(double, tackle_rand_factor, 2.0) \
  X(double, tackle_width, 1.25) \
  X(bool, team_actuator_noise, false) \
  X(std::string, team_l_start, "") \
  X(std::string, team_r_start, "") \
  X(int, text_log_compression, 0) \
  X(bool, text_log_dated, true) \
  X(std::string, text_log_dir, "./") \
  X(bool, text_log_fixed, false) \
  X(std::string, text_log_fixed_name, "rcssserver") \
  X(bool, text_logging, true) \
  X(bool, use_offside, true) \
  X(bool, verbose, false) \
  X(double, visible_angle, 90.0) \
  X(double, visible_distance, 3.0) \
  X(double, wind_ang, 0.0) \
  X(double, wind_dir, 0.0) \
  X(double, wind_force, 0.0) \
  X(bool, wind_none, false) \
  X(double, wind_rand, 0.0) \
  X(bool, wind_random, false)

#define UNISON_PLAYER_PARAMS(X) \
  X(bool, allow_mult_default_type, false) \
  X(double, catchable_area_l_stretch_max, 1.3) \
  X(double, catchable_area_l_stretch_min, 1.0) \
  X(double, dash_power_rate_delta_max, 0.0) \
  X(double, dash_power_rate_delta_min, 0.0) \
  X(double, effort_max_delta_factor, -0.004) \
  X(double, effort_min_delta_factor, -0.004) \
  X(double, extra_stamina_delta_max, 50.0) \
  X(double, extra_stamina_delta_min, 0.0) \
  X(double, foul_detect_probability_delta_factor, 0.0) \
  X(double, inertia_moment_delta_factor, 25.0) \
  X(double, kick_power_rate_delta_max, 0.0) \
  X(double, kick_power_rate_delta_min, 0.0) \
  X(double, kick_rand_delta_factor, 1.0) \
  X(double, kickable_margin_delta_max, 0.1) \
  X(double, kickable_margin_delta_min, -0.1) \
  X(double, new_dash_power_rate_delta_max, 0.0008) \
  X(double, new_dash_power_rate_delta_min, -0.0012) \
  X(double, new_stamina_inc_max_delta_factor, -6000.0) \
  X(double, player_decay_delta_max, 0.1) \
  X(double, player_decay_delta_min, -0.1) \
  X(double, player_size_delta_factor, -100.0) \
  X(double, player_speed_max_delta_max, 0.0) \
  X(double, player_speed_max_delta_min, 0.0) \
  X(int, player_types, 18) \
  X(int, pt_max, 1) \
  X(int, random_seed, -1) \
  X(double, stamina_inc_max_delta_factor, 0.0) \
  X(int, subs_max, 3)

#define UNISON_PLAYER_TYPE_FIELDS(X) \
  X(int, id, 0) \
  X(double, player_speed_max, 1.05) \
  X(double, stamina_inc_max, 45.0) \
  X(double, player_decay, 0.4) \
  X(double, inertia_moment, 5.0) \
  X(double, dash_power_rate, 0.006) \
  X(double, player_size, 0.3) \
  X(double, kickable_margin, 0.7) \
  X(double, kick_rand, 0.1) \
  X(double, extra_stamina, 50.0) \
  X(double, effort_max, 1.0) \
  X(double, effort_min, 0.6) \
  X(double, kick_power_rate, 0.027) \
  X(double, foul_detect_probability, 0.5) \
  X(double, catchable_area_l_stretch, 1.0) \
  X(double, unum_far_length, 20.0) \
  X(double, unum_too_far_length, 40.0) \
  X(double, team_far_length, 125.096) \
  X(double, team_too_far_length, 125.096) \
  X(double, player_max_observation_length, 125.096) \
  X(double, ball_vel_far_length, 20.0) \
  X(double, ball_vel_too_far_length, 40.0) \
  X(double, ball_max_observation_length, 125.096) \
  X(double, flag_chg_far_length, 20.0) \
  X(double, flag_chg_too_far_length, 40.0) \
  X(double, flag_max_observation_length, 125.096)


/// Parameters the server sends in (server_param ...); units as rcssserver (m, m/cycle, cycles, ms, deg).
struct ServerParams {
#define UNISON_DECLARE_FIELD(type, name, def) type name = def;
  UNISON_SERVER_PARAMS(UNISON_DECLARE_FIELD)

  /// Calls f(name, field&) for every parameter, in rcssserver's order.
  template <typename F>
  void for_each(F&& f) {
#define UNISON_VISIT_FIELD(type, name, def) f(std::string_view{#name}, name);
    UNISON_SERVER_PARAMS(UNISON_VISIT_FIELD)
  }
  template <typename F>
  void for_each(F&& f) const {
    UNISON_SERVER_PARAMS(UNISON_VISIT_FIELD)
  }
  friend bool operator==(const ServerParams&, const ServerParams&) = default;

  // Pitch constants of rcssserver (serverparam.cpp), not sent in server_param.
  static constexpr double kPitchLength = 105.0;
  static constexpr double kPitchWidth = 68.0;
  static constexpr double kPitchMargin = 5.0;
  static constexpr double kCenterCircleR = 9.15;
  static constexpr double kPenaltyAreaLength = 16.5;
  static constexpr double kPenaltyAreaWidth = 40.32;
  static constexpr double kGoalAreaLength = 5.5;
  static constexpr double kGoalAreaWidth = 18.32;
  static constexpr double kGoalDepth = 2.44;
  static constexpr double kPenaltySpotDist = 11.0;
  static constexpr double kCornerArcR = 1.0;
  static constexpr double kGoalPostRadius = 0.06;
  static constexpr double kKickOffClearDistance = kCenterCircleR;

  /// Half time in cycles: rcssserver reads half_time in seconds and multiplies by 1000/simulator_step.
  [[nodiscard]] int half_time_cycles() const { return half_time * 1000 / simulator_step; }
  [[nodiscard]] int extra_half_time_cycles() const { return extra_half_time * 1000 / simulator_step; }
};

/// Parameters of the heterogeneous player generator, sent in (player_param ...).
struct PlayerParams {
  UNISON_PLAYER_PARAMS(UNISON_DECLARE_FIELD)
  template <typename F>
  void for_each(F&& f) {
    UNISON_PLAYER_PARAMS(UNISON_VISIT_FIELD)
  }
  template <typename F>
  void for_each(F&& f) const {
    UNISON_PLAYER_PARAMS(UNISON_VISIT_FIELD)
  }
  friend bool operator==(const PlayerParams&, const PlayerParams&) = default;
};

/// One heterogeneous player type, sent in (player_type (id N) ...). Defaults = type 0 with
/// rcssserver's default server params.
struct PlayerType {
  UNISON_PLAYER_TYPE_FIELDS(UNISON_DECLARE_FIELD)
  template <typename F>
  void for_each(F&& f) {
    UNISON_PLAYER_TYPE_FIELDS(UNISON_VISIT_FIELD)
  }
  template <typename F>
  void for_each(F&& f) const {
    UNISON_PLAYER_TYPE_FIELDS(UNISON_VISIT_FIELD)
  }
  friend bool operator==(const PlayerType&, const PlayerType&) = default;

  /// player_size + kickable_margin + ball_size [m] (rcssserver's kickable area).
  [[nodiscard]] double kickable_area(double ball_size) const { return player_size + kickable_margin + ball_size; }
  /// Top speed reachable by dashing at max power with full effort [m/cycle], capped by player_speed_max.
  [[nodiscard]] double real_speed_max(double max_dash_power) const {
    const double v = max_dash_power * dash_power_rate * effort_max / (1.0 - player_decay);
    return v < player_speed_max ? v : player_speed_max;
  }

  /// Type 0 as the server derives it from its server params (heteroplayer.cpp default type).
  static PlayerType default_type(const ServerParams& sp);
};
#undef UNISON_DECLARE_FIELD
#undef UNISON_VISIT_FIELD

}  // namespace unison
