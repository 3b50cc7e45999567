# Test-only readers of the real-server recordings in tests/fixtures, built on core/logio and
# core/protocol so that the tests read the recordings with the parsers the programs use.
unison_add_library(test_support SOURCES src/fixture_trace.cpp src/golden_scenario.cpp
                   DEPS unison::protocol unison::logio)
# The recordings replayed against our server in-process (golden replay and sensor tests); a
# separate library so that the readers above do not depend on the server.
unison_add_library(test_support_server SOURCES src/server_replay.cpp
                   DEPS unison::test_support unison::server unison::net)
# The main() of every test binary (unison_add_test): an all-skipped binary exits 77, CTest's skip.
add_library(unison_gtest_main STATIC src/gtest_main.cpp)
target_link_libraries(unison_gtest_main PUBLIC GTest::gtest)
unison_target_defaults(unison_gtest_main)
