# unison-coach and unison-player as programs: against the real rcssserver (env RCSSSERVER, else
# skipped), a fake coach-port server, and a server restart.
find_package(Threads REQUIRED)
unison_add_test(rcssserver_match_integration_test SOURCES rcssserver_match_test.cpp DEPS Threads::Threads
                LABELS integration)
target_compile_definitions(rcssserver_match_integration_test PRIVATE
  UNISON_PLAYER_BIN="$<TARGET_FILE:unison-player>" UNISON_COACH_BIN="$<TARGET_FILE:unison-coach>")
add_dependencies(rcssserver_match_integration_test unison-player unison-coach)
# unison-server is looked up at run time (no build dependency: another group builds it).
unison_add_test(coach_app_integration_test SOURCES coach_app_test.cpp
                DEPS unison::net unison::logio nlohmann_json::nlohmann_json Threads::Threads LABELS integration)
unison_add_test(server_restart_integration_test SOURCES server_restart_test.cpp DEPS Threads::Threads
                LABELS integration)
foreach(t coach_app_integration_test server_restart_integration_test)
  target_compile_definitions(${t} PRIVATE UNISON_PLAYER_BIN="$<TARGET_FILE:unison-player>"
    UNISON_COACH_BIN="$<TARGET_FILE:unison-coach>" UNISON_SERVER_BIN="${CMAKE_BINARY_DIR}/bin/unison-server")
  add_dependencies(${t} unison-player unison-coach)
endforeach()
