unison_add_test(coordination_test SOURCES assignment_test.cpp cost_model_test.cpp situation_test.cpp pass_search_test.cpp
                priority_list_test.cpp team_assignment_test.cpp task_test.cpp coordinator_test.cpp monitor_test.cpp
                team_view_test.cpp pitch_rules_test.cpp DEPS unison::test_support unison::coordination unison::decision unison::formation unison::predictor
                unison::server)
