# Replay of the real-server physics traces (read by tests/support) and core/sim properties.
unison_add_test(sim_golden_test SOURCES golden_physics_test.cpp DEPS unison::sim unison::test_support)
unison_add_test(sim_test SOURCES sim_test.cpp DEPS unison::sim)
