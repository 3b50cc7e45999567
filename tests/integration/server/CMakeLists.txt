# unison-server end to end over UDP on 127.0.0.1 with 22 scripted C++ clients.
unison_add_test(server_match_integration_test SOURCES server_match_test.cpp
  DEPS unison::server unison::net unison::logio unison::protocol LABELS integration)
# The app itself: SIGINT ends it with complete logs, the teams it started are stopped.
unison_add_test(server_app_integration_test SOURCES server_app_test.cpp
  DEPS unison::logio LABELS integration)
target_compile_definitions(server_app_integration_test PRIVATE UNISON_SERVER_BIN="$<TARGET_FILE:unison-server>")
add_dependencies(server_app_integration_test unison-server)
# helios-base vs helios-base on unison-server when HELIOS_BASE_DIR points at a helios-base build.
unison_add_test(server_helios_integration_test SOURCES helios_match_test.cpp DEPS unison::logio LABELS integration)
target_compile_definitions(server_helios_integration_test PRIVATE UNISON_SERVER_BIN="$<TARGET_FILE:unison-server>")
add_dependencies(server_helios_integration_test unison-server)
