# unison::logstats: kicks, passes, shots, possession and the other match figures of any team's
# rcg/rcl logs (loganalyzer3 / rcgamestats style), with CSV, JSON and SVG output.
unison_add_library(logstats
  SOURCES src/game.cpp src/events.cpp src/stats.cpp src/output.cpp src/svg.cpp src/decision_log.cpp
          src/wm_error.cpp src/debug_client_log.cpp src/record_lines.cpp
  DEPS unison::logio unison::model nlohmann_json::nlohmann_json
  PRIVATE_DEPS fmt::fmt)

unison_add_executable(unison-logstats
  SOURCES app/main.cpp
  DEPS unison::logstats unison::cli fmt::fmt)
