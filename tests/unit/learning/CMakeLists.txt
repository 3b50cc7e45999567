unison_add_test(learning_test SOURCES rprop_test.cpp trainer_test.cpp DEPS unison::learning)
