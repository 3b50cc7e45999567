#pragma once
// ServerParams, PlayerParams, PlayerType: every rcssserver 19 parameter by its rcssserver name,
// with rcssserver 19.0.0's default (taken from a real server's (server_param ...) message;
// the recorded run's non-default options auto_mode, synch_mode, nr_extra_halfs,
// penalty_shoot_outs and the log dirs were set back to serverparam.cpp's defaults). The tables
// hold the full list the monitor and the rcg get (202 server params), of which a v18 player gets
// 196 and a v19 player 200; player_type has 26 fields for v18 and 30 for v19.
// Known type difference: rcssserver's keepaway_length/keepaway_width are doubles; kept int here.
// The X-macro lists are the single table that parsing, serializing, the server's
// `server::name=value` options and --help are generated from. Order = rcssserver's (alphabetical
// for server_param/player_param, the message order for player_type).

#include <string>
#include <string_view>

namespace unison {

/// min_version of the parameters that only the monitor and the game log receive (rcssserver's 999).
inline constexpr int kParamsForMonitor = 999;

// X(type, rcssserver_name, default, min_version)
// min_version is the protocol version from which rcssserver sends the parameter (its version tag
// in serverparam.cpp / playerparam.cpp / heteroplayer.cpp): a client of protocol v gets exactly
// the parameters with min_version <= v. kParamsForMonitor (999) marks parameters that only the
// monitor and the game log get (coach_msg_file, max_monitors).
#define UNISON_SERVER_PARAMS(X)                                  \
  X(double, audio_cut_dist, 50.0, 7)                             \
  X(bool, auto_mode, false, 9)                                   \
  X(double, back_dash_rate, 0.7, 13)                             \
  X(bool, back_passes, true, 8)                                  \
  X(double, ball_accel_max, 2.7, 7)                              \
  X(double, ball_decay, 0.94, 7)                                 \
  X(double, ball_rand, 0.05, 7)                                  \
  X(double, ball_size, 0.085, 7)                                 \
  X(double, ball_speed_max, 3.0, 7)                              \
  X(double, ball_stuck_area, 3.0, 11)                            \
  X(double, ball_weight, 0.2, 7)                                 \
  X(int, catch_ban_cycle, 5, 7)                                  \
  X(double, catch_probability, 1.0, 7)                           \
  X(double, catchable_area_l, 1.2, 7)                            \
  X(double, catchable_area_w, 1.0, 7)                            \
  X(double, ckick_margin, 1.0, 7)                                \
  X(int, clang_advice_win, 1, 7)                                 \
  X(int, clang_define_win, 1, 7)                                 \
  X(int, clang_del_win, 1, 8)                                    \
  X(int, clang_info_win, 1, 7)                                   \
  X(int, clang_mess_delay, 50, 7)                                \
  X(int, clang_mess_per_cycle, 1, 7)                             \
  X(int, clang_meta_win, 1, 7)                                   \
  X(int, clang_rule_win, 1, 8)                                   \
  X(int, clang_win_size, 300, 7)                                 \
  X(bool, coach, false, 7)                                       \
  X(std::string, coach_msg_file, "", 999)                        \
  X(int, coach_port, 6001, 8)                                    \
  X(bool, coach_w_referee, false, 7)                             \
  X(int, connect_wait, 300, 9)                                   \
  X(double, control_radius, 2.0, 7)                              \
  X(double, dash_angle_step, 1.0, 13)                            \
  X(double, dash_power_rate, 0.006, 7)                           \
  X(double, dist_noise_rate, 0.0125, 19)                         \
  X(int, drop_ball_time, 100, 7)                                 \
  X(double, effort_dec, 0.005, 7)                                \
  X(double, effort_dec_thr, 0.3, 7)                              \
  X(double, effort_inc, 0.01, 7)                                 \
  X(double, effort_inc_thr, 0.6, 7)                              \
  X(double, effort_init, 1.0, 7)                                 \
  X(double, effort_min, 0.6, 7)                                  \
  X(int, extra_half_time, 100, 13)                               \
  X(double, extra_stamina, 50.0, 12)                             \
  X(std::string, fixed_teamname_l, "", 16)                       \
  X(std::string, fixed_teamname_r, "", 16)                       \
  X(double, focus_dist_noise_rate, 0.0125, 19)                   \
  X(bool, forbid_kick_off_offside, true, 7)                      \
  X(int, foul_cycles, 5, 14)                                     \
  X(double, foul_detect_probability, 0.5, 14)                    \
  X(double, foul_exponent, 10.0, 14)                             \
  X(bool, free_kick_faults, true, 8)                             \
  X(int, freeform_send_period, 20, 8)                            \
  X(int, freeform_wait_period, 600, 8)                           \
  X(bool, fullstate_l, false, 7)                                 \
  X(bool, fullstate_r, false, 7)                                 \
  X(int, game_log_compression, 0, 8)                             \
  X(bool, game_log_dated, true, 8)                               \
  X(std::string, game_log_dir, "./", 8)                          \
  X(bool, game_log_fixed, false, 8)                              \
  X(std::string, game_log_fixed_name, "rcssserver", 8)           \
  X(int, game_log_version, 6, 8)                                 \
  X(bool, game_logging, true, 8)                                 \
  X(int, game_over_wait, 100, 9)                                 \
  X(double, goal_width, 14.02, 7)                                \
  X(int, goalie_max_moves, 2, 7)                                 \
  X(bool, golden_goal, false, 14)                                \
  X(int, half_time, 300, 7)                                      \
  X(int, hear_decay, 1, 7)                                       \
  X(int, hear_inc, 1, 7)                                         \
  X(int, hear_max, 1, 7)                                         \
  X(double, illegal_defense_dist_x, 16.5, 16)                    \
  X(int, illegal_defense_duration, 20, 16)                       \
  X(int, illegal_defense_number, 0, 16)                          \
  X(double, illegal_defense_width, 40.32, 16)                    \
  X(double, inertia_moment, 5.0, 7)                              \
  X(bool, keepaway, false, 9)                                    \
  X(int, keepaway_length, 20, 9)                                 \
  X(bool, keepaway_log_dated, true, 9)                           \
  X(std::string, keepaway_log_dir, "./", 9)                      \
  X(bool, keepaway_log_fixed, false, 9)                          \
  X(std::string, keepaway_log_fixed_name, "rcssserver", 9)       \
  X(bool, keepaway_logging, true, 9)                             \
  X(int, keepaway_start, -1, 9)                                  \
  X(int, keepaway_width, 20, 9)                                  \
  X(int, kick_off_wait, 100, 9)                                  \
  X(double, kick_power_rate, 0.027, 7)                           \
  X(double, kick_rand, 0.1, 7)                                   \
  X(double, kick_rand_factor_l, 1.0, 7)                          \
  X(double, kick_rand_factor_r, 1.0, 7)                          \
  X(double, kickable_margin, 0.7, 7)                             \
  X(double, land_dist_noise_rate, 0.00125, 19)                   \
  X(double, land_focus_dist_noise_rate, 0.00125, 19)             \
  X(std::string, landmark_file, "~/.rcssserver-landmark.xml", 8) \
  X(std::string, log_date_format, "%Y%m%d%H%M%S-", 8)            \
  X(bool, log_times, false, 8)                                   \
  X(double, max_back_tackle_power, 0.0, 12)                      \
  X(double, max_catch_angle, 90.0, 17)                           \
  X(double, max_dash_angle, 180.0, 13)                           \
  X(double, max_dash_power, 100.0, 13)                           \
  X(int, max_goal_kicks, 3, 8)                                   \
  X(int, max_monitors, -1, 999)                                  \
  X(double, max_tackle_power, 100.0, 12)                         \
  X(double, maxmoment, 180.0, 7)                                 \
  X(double, maxneckang, 90.0, 7)                                 \
  X(double, maxneckmoment, 180.0, 7)                             \
  X(double, maxpower, 100.0, 7)                                  \
  X(double, min_catch_angle, -90.0, 17)                          \
  X(double, min_dash_angle, -180.0, 13)                          \
  X(double, min_dash_power, 0.0, 13)                             \
  X(double, minmoment, -180.0, 7)                                \
  X(double, minneckang, -90.0, 7)                                \
  X(double, minneckmoment, -180.0, 7)                            \
  X(double, minpower, -100.0, 7)                                 \
  X(int, nr_extra_halfs, 2, 9)                                   \
  X(int, nr_normal_halfs, 2, 9)                                  \
  X(double, offside_active_area_size, 2.5, 7)                    \
  X(double, offside_kick_margin, 9.15, 7)                        \
  X(int, olcoach_port, 6002, 8)                                  \
  X(bool, old_coach_hear, false, 7)                              \
  X(bool, pen_allow_mult_kicks, true, 9)                         \
  X(int, pen_before_setup_wait, 10, 9)                           \
  X(bool, pen_coach_moves_players, true, 9)                      \
  X(double, pen_dist_x, 42.5, 9)                                 \
  X(int, pen_max_extra_kicks, 5, 9)                              \
  X(double, pen_max_goalie_dist_x, 14.0, 9)                      \
  X(int, pen_nr_kicks, 5, 9)                                     \
  X(bool, pen_random_winner, false, 9)                           \
  X(int, pen_ready_wait, 10, 9)                                  \
  X(int, pen_setup_wait, 70, 9)                                  \
  X(int, pen_taken_wait, 150, 9)                                 \
  X(bool, penalty_shoot_outs, true, 9)                           \
  X(double, player_accel_max, 1.0, 7)                            \
  X(double, player_decay, 0.4, 7)                                \
  X(double, player_rand, 0.1, 7)                                 \
  X(double, player_size, 0.3, 7)                                 \
  X(double, player_speed_max, 1.05, 7)                           \
  X(double, player_speed_max_min, 0.75, 12)                      \
  X(double, player_weight, 60.0, 7)                              \
  X(int, point_to_ban, 5, 8)                                     \
  X(int, point_to_duration, 20, 8)                               \
  X(int, port, 6000, 8)                                          \
  X(double, prand_factor_l, 1.0, 7)                              \
  X(double, prand_factor_r, 1.0, 7)                              \
  X(bool, profile, false, 8)                                     \
  X(bool, proper_goal_kicks, false, 8)                           \
  X(double, quantize_step, 0.1, 7)                               \
  X(double, quantize_step_l, 0.01, 7)                            \
  X(bool, record_messages, false, 8)                             \
  X(double, recover_dec, 0.002, 7)                               \
  X(double, recover_dec_thr, 0.3, 7)                             \
  X(double, recover_init, 1.0, 9)                                \
  X(double, recover_min, 0.5, 7)                                 \
  X(int, recv_step, 10, 7)                                       \
  X(double, red_card_probability, 0.0, 15)                       \
  X(int, say_coach_cnt_max, 128, 7)                              \
  X(int, say_coach_msg_size, 128, 7)                             \
  X(int, say_msg_size, 10, 7)                                    \
  X(bool, send_comms, false, 8)                                  \
  X(int, send_step, 150, 7)                                      \
  X(int, send_vi_step, 100, 7)                                   \
  X(int, sense_body_step, 100, 7)                                \
  X(double, side_dash_rate, 0.4, 13)                             \
  X(int, simulator_step, 100, 7)                                 \
  X(int, slow_down_factor, 1, 7)                                 \
  X(double, slowness_on_top_for_left_team, 1.0, 8)               \
  X(double, slowness_on_top_for_right_team, 1.0, 8)              \
  X(double, stamina_capacity, 130600.0, 13)                      \
  X(double, stamina_inc_max, 45.0, 7)                            \
  X(double, stamina_max, 8000.0, 7)                              \
  X(int, start_goal_l, 0, 7)                                     \
  X(int, start_goal_r, 0, 7)                                     \
  X(double, stopped_ball_vel, 0.01, 8)                           \
  X(int, synch_micro_sleep, 1, 8)                                \
  X(bool, synch_mode, false, 8)                                  \
  X(int, synch_offset, 60, 8)                                    \
  X(int, synch_see_offset, 0, 12)                                \
  X(double, tackle_back_dist, 0.0, 8)                            \
  X(int, tackle_cycles, 10, 8)                                   \
  X(double, tackle_dist, 2.0, 8)                                 \
  X(double, tackle_exponent, 6.0, 8)                             \
  X(double, tackle_power_rate, 0.027, 8)                         \
  X(double, tackle_rand_factor, 2.0, 14)                         \
  X(double, tackle_width, 1.25, 8)                               \
  X(bool, team_actuator_noise, false, 7)                         \
  X(std::string, team_l_start, "", 9)                            \
  X(std::string, team_r_start, "", 9)                            \
  X(int, text_log_compression, 0, 8)                             \
  X(bool, text_log_dated, true, 8)                               \
  X(std::string, text_log_dir, "./", 8)                          \
  X(bool, text_log_fixed, false, 8)                              \
  X(std::string, text_log_fixed_name, "rcssserver", 8)           \
  X(bool, text_logging, true, 8)                                 \
  X(bool, use_offside, true, 7)                                  \
  X(bool, verbose, false, 8)                                     \
  X(double, visible_angle, 90.0, 7)                              \
  X(double, visible_distance, 3.0, 7)                            \
  X(double, wind_ang, 0.0, 7)                                    \
  X(double, wind_dir, 0.0, 7)                                    \
  X(double, wind_force, 0.0, 7)                                  \
  X(bool, wind_none, false, 7)                                   \
  X(double, wind_rand, 0.0, 7)                                   \
  X(bool, wind_random, false, 7)

#define UNISON_PLAYER_PARAMS(X)                            \
  X(bool, allow_mult_default_type, false, 12)              \
  X(double, catchable_area_l_stretch_max, 1.3, 14)         \
  X(double, catchable_area_l_stretch_min, 1.0, 14)         \
  X(double, dash_power_rate_delta_max, 0.0, 7)             \
  X(double, dash_power_rate_delta_min, 0.0, 7)             \
  X(double, effort_max_delta_factor, -0.004, 7)            \
  X(double, effort_min_delta_factor, -0.004, 7)            \
  X(double, extra_stamina_delta_max, 50.0, 7)              \
  X(double, extra_stamina_delta_min, 0.0, 7)               \
  X(double, foul_detect_probability_delta_factor, 0.0, 14) \
  X(double, inertia_moment_delta_factor, 25.0, 7)          \
  X(double, kick_power_rate_delta_max, 0.0, 14)            \
  X(double, kick_power_rate_delta_min, 0.0, 14)            \
  X(double, kick_rand_delta_factor, 1.0, 7)                \
  X(double, kickable_margin_delta_max, 0.1, 7)             \
  X(double, kickable_margin_delta_min, -0.1, 7)            \
  X(double, new_dash_power_rate_delta_max, 0.0008, 8)      \
  X(double, new_dash_power_rate_delta_min, -0.0012, 8)     \
  X(double, new_stamina_inc_max_delta_factor, -6000.0, 8)  \
  X(double, player_decay_delta_max, 0.1, 7)                \
  X(double, player_decay_delta_min, -0.1, 7)               \
  X(double, player_size_delta_factor, -100.0, 7)           \
  X(double, player_speed_max_delta_max, 0.0, 7)            \
  X(double, player_speed_max_delta_min, 0.0, 7)            \
  X(int, player_types, 18, 7)                              \
  X(int, pt_max, 1, 7)                                     \
  X(int, random_seed, -1, 8)                               \
  X(double, stamina_inc_max_delta_factor, 0.0, 7)          \
  X(int, subs_max, 3, 7)

#define UNISON_PLAYER_TYPE_FIELDS(X)                    \
  X(int, id, 0, 7)                                      \
  X(double, player_speed_max, 1.05, 7)                  \
  X(double, stamina_inc_max, 45.0, 7)                   \
  X(double, player_decay, 0.4, 7)                       \
  X(double, inertia_moment, 5.0, 7)                     \
  X(double, dash_power_rate, 0.006, 7)                  \
  X(double, player_size, 0.3, 7)                        \
  X(double, kickable_margin, 0.7, 7)                    \
  X(double, kick_rand, 0.1, 7)                          \
  X(double, extra_stamina, 50.0, 7)                     \
  X(double, effort_max, 1.0, 7)                         \
  X(double, effort_min, 0.6, 7)                         \
  X(double, kick_power_rate, 0.027, 14)                 \
  X(double, foul_detect_probability, 0.5, 14)           \
  X(double, catchable_area_l_stretch, 1.0, 14)          \
  X(double, unum_far_length, 20.0, 18)                  \
  X(double, unum_too_far_length, 40.0, 18)              \
  X(double, team_far_length, 125.096, 18)               \
  X(double, team_too_far_length, 125.096, 18)           \
  X(double, player_max_observation_length, 125.096, 18) \
  X(double, ball_vel_far_length, 20.0, 18)              \
  X(double, ball_vel_too_far_length, 40.0, 18)          \
  X(double, ball_max_observation_length, 125.096, 18)   \
  X(double, flag_chg_far_length, 20.0, 18)              \
  X(double, flag_chg_too_far_length, 40.0, 18)          \
  X(double, flag_max_observation_length, 125.096, 18)   \
  X(double, dist_noise_rate, 0.0125, 19)                \
  X(double, focus_dist_noise_rate, 0.0125, 19)          \
  X(double, land_dist_noise_rate, 0.00125, 19)          \
  X(double, land_focus_dist_noise_rate, 0.00125, 19)

/// Parameters the server sends in (server_param ...); units as rcssserver (m, m/cycle, cycles, ms, deg).
struct ServerParams {
#define UNISON_DECLARE_FIELD(type, name, def, ver) type name = def;
  UNISON_SERVER_PARAMS(UNISON_DECLARE_FIELD)

  /// Calls f(name, field&) for every parameter, in rcssserver's order.
  template <typename F>
  void for_each(F&& f) {
#define UNISON_VISIT_FIELD(type, name, def, ver) f(std::string_view{#name}, name);
    UNISON_SERVER_PARAMS(UNISON_VISIT_FIELD)
  }
  template <typename F>
  void for_each(F&& f) const {
    UNISON_SERVER_PARAMS(UNISON_VISIT_FIELD)
  }
  /// Calls f(name, field&, min_version) for every parameter, in rcssserver's order.
  template <typename F>
  void for_each_versioned(F&& f) {
#define UNISON_VISIT_FIELD_V(type, name, def, ver) f(std::string_view{#name}, name, int{ver});
    UNISON_SERVER_PARAMS(UNISON_VISIT_FIELD_V)
  }
  template <typename F>
  void for_each_versioned(F&& f) const {
    UNISON_SERVER_PARAMS(UNISON_VISIT_FIELD_V)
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
  template <typename F>
  void for_each_versioned(F&& f) {
    UNISON_PLAYER_PARAMS(UNISON_VISIT_FIELD_V)
  }
  template <typename F>
  void for_each_versioned(F&& f) const {
    UNISON_PLAYER_PARAMS(UNISON_VISIT_FIELD_V)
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
  template <typename F>
  void for_each_versioned(F&& f) {
    UNISON_PLAYER_TYPE_FIELDS(UNISON_VISIT_FIELD_V)
  }
  template <typename F>
  void for_each_versioned(F&& f) const {
    UNISON_PLAYER_TYPE_FIELDS(UNISON_VISIT_FIELD_V)
  }
  friend bool operator==(const PlayerType&, const PlayerType&) = default;

  /// player_size + kickable_margin + ball_size [m] (rcssserver's kickable area).
  [[nodiscard]] double kickable_area(double ball_size) const {
    return player_size + kickable_margin + ball_size;
  }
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
#undef UNISON_VISIT_FIELD_V

}  // namespace unison
