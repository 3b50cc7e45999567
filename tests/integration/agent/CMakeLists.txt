# The world model's accuracy over a short match it plays (unison-server + both teams), or over the
# played match in env UNISON_MATCH_DIR.
find_package(Threads REQUIRED)
unison_add_test(match_accuracy_integration_test SOURCES match_accuracy_test.cpp
                DEPS unison::logio nlohmann_json::nlohmann_json Threads::Threads LABELS integration)
target_compile_definitions(match_accuracy_integration_test PRIVATE
  UNISON_PLAYER_BIN="$<TARGET_FILE:unison-player>" UNISON_COACH_BIN="$<TARGET_FILE:unison-coach>"
  UNISON_SERVER_BIN="$<TARGET_FILE:unison-server>")
add_dependencies(match_accuracy_integration_test unison-player unison-coach unison-server)
