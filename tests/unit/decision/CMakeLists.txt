unison_add_test(decision_test SOURCES brain_test.cpp DEPS unison::decision unison::server unison::test_support)
