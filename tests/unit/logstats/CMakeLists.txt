unison_add_test(logstats_test
  SOURCES logstats_test.cpp
  DEPS unison::logstats unison::logio)
# The batch test runs the app itself.
target_compile_definitions(logstats_test PRIVATE UNISON_LOGSTATS_BIN="$<TARGET_FILE:unison-logstats>")
add_dependencies(logstats_test unison-logstats)
