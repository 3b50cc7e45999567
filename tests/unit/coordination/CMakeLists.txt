unison_add_test(coordination_test SOURCES assignment_test.cpp soccer_test.cpp coordinator_test.cpp monitor_test.cpp
                team_view_test.cpp pitch_rules_test.cpp DEPS unison::coordination unison::decision unison::formation unison::predictor
                unison::server)
