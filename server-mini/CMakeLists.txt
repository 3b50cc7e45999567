# server-mini/: the rcssserver-compatible server, built on core/ only.
unison_add_library(server
  SOURCES
    src/options.cpp
    src/match.cpp
    src/session.cpp
    src/player_types.cpp
    src/net/admission.cpp
    src/game_log.cpp
    src/player_sessions.cpp
    src/handshake.cpp
    src/command_executor.cpp
    src/hearing.cpp
    src/cycle_scheduler.cpp
    src/server.cpp
    src/coach/coach_view.cpp
    src/coach/coach_commands.cpp
    src/coach/substitution.cpp
    src/coach/trainer_port.cpp
    src/coach/online_coach_port.cpp
    src/monitor/monitor_port.cpp
    src/sensors/sensors.cpp
    src/referee/time_rule.cpp
    src/referee/auto_kick_off_rule.cpp
    src/referee/goal_rule.cpp
    src/referee/out_of_field_rule.cpp
    src/referee/set_play_rule.cpp
    src/referee/drop_ball_rule.cpp
    src/referee/stoppage_rule.cpp
    src/referee/offside_rule.cpp
    src/referee/catch_rule.cpp
    src/referee/foul_rule.cpp
    src/referee/penalty_rule.cpp
  DEPS unison::base unison::geom unison::model unison::sim unison::protocol unison::net unison::logio fmt::fmt)
unison_add_executable(unison-server SOURCES app/main.cpp DEPS unison::server)
