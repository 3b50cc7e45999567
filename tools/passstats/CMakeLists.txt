# unison::passstats: the paper's pass-match quotient and go2ball statistics from decision logs and
# rcg/rcl (on top of unison::logstats' pass detection), and the statistics of runs of matches.
unison_add_library(passstats
  SOURCES src/passstats.cpp src/summary.cpp
  DEPS unison::logstats nlohmann_json::nlohmann_json
  PRIVATE_DEPS fmt::fmt)

unison_add_executable(unison-passstats
  SOURCES app/passstats_main.cpp
  DEPS unison::passstats unison::cli fmt::fmt)

unison_add_executable(unison-runsummary
  SOURCES app/runsummary_main.cpp
  DEPS unison::passstats unison::cli fmt::fmt)
