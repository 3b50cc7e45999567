unison_add_test(logstats_test
  SOURCES logstats_test.cpp
  DEPS unison::logstats unison::logio)
# The batch test runs the app itself.
target_compile_definitions(logstats_test PRIVATE UNISON_LOGSTATS_BIN="$<TARGET_FILE:unison-logstats>")
add_dependencies(logstats_test unison-logstats)

# unison-logstats --wm-error and the GameLog additions (body angles, comm_breakdown windows).
unison_add_test(logstats_wm_test
  SOURCES wm_error_app_test.cpp
  DEPS unison::logstats unison::logio nlohmann_json::nlohmann_json)
target_compile_definitions(logstats_wm_test PRIVATE UNISON_LOGSTATS_BIN="$<TARGET_FILE:unison-logstats>")
add_dependencies(logstats_wm_test unison-logstats)

# librcsc (helios-base) debug-server logs (*.dcl) as decision logs, and --wm-error on them.
unison_add_test(logstats_dcl_test
  SOURCES debug_client_log_test.cpp
  DEPS unison::logstats unison::logio nlohmann_json::nlohmann_json)
target_compile_definitions(logstats_dcl_test PRIVATE UNISON_LOGSTATS_BIN="$<TARGET_FILE:unison-logstats>")
add_dependencies(logstats_dcl_test unison-logstats)
