unison_add_test(server_options_test SOURCES options_test.cpp DEPS unison::server)
unison_add_test(server_referee_test SOURCES referee_test.cpp DEPS unison::server)
unison_add_test(server_session_test SOURCES session_test.cpp DEPS unison::server unison::test_support)
# Datagram admission: size check, NUL cut, binary check and their counters (every server socket).
unison_add_test(server_admission_test SOURCES admission_test.cpp DEPS unison::server)
unison_add_test(server_server_test SOURCES server_test.cpp DEPS unison::server unison::net unison::test_support)
unison_add_test(server_referee_golden_test SOURCES referee_golden_test.cpp DEPS unison::server unison::test_support)
unison_add_test(server_referee_rules_test SOURCES referee_rules_test.cpp DEPS unison::server)
# Trainer, online coach and substitutions against golden/errors/errors.txt (E1 coach probes, E2a, E2b).
unison_add_test(server_coach_trainer_test SOURCES coach_trainer_test.cpp DEPS unison::server unison::net unison::test_support_server)
# The golden physics/referee scenarios replayed through the whole server (trainer + players).
unison_add_test(server_golden_replay_test SOURCES golden_replay_test.cpp DEPS unison::server unison::test_support_server)
# The sensor recordings (golden/sensors): our see/sense_body against the real ones and the ground truth.
unison_add_test(server_sensors_golden_test SOURCES sensors_golden_test.cpp DEPS unison::server unison::test_support_server)
# The second-half kick-off recovers the players (Stadium::kickOff), against the real full-match log.
unison_add_test(server_half_time_recovery_test SOURCES half_time_recovery_test.cpp DEPS unison::server unison::test_support)
# sense_body (speed dir, head_angle) and hear directions truncated as rcssserver Rad2IDeg, against golden/sensors.
unison_add_test(server_sense_body_rounding_test SOURCES sense_body_rounding_test.cpp DEPS unison::server unison::test_support)
# The foul referee (FoulRef: tackle fouls, cards, the red-carded player sent off), the v14 markers, and the real log's fouls.
unison_add_test(server_foul_rule_test SOURCES foul_rule_test.cpp DEPS unison::server unison::test_support)
