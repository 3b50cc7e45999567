# server-mini/: the rcssserver-compatible server, built on core/ only.
unison_add_library(server
  SOURCES
    src/options.cpp
    src/match.cpp
    src/session.cpp
    src/player_types.cpp
    src/server.cpp
    src/coach/coach_view.cpp
    src/coach/substitution.cpp
    src/coach/trainer.cpp
    src/coach/online_coach.cpp
    src/monitor/monitor.cpp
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
