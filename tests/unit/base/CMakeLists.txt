unison_add_test(base_test SOURCES expected_test.cpp rng_test.cpp DEPS unison::base)
