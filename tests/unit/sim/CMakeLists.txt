# Replay of the real-server physics traces (the reader is test-only) and core/sim properties.
unison_add_test(sim_golden_test SOURCES golden_physics_test.cpp golden_trace.cpp DEPS unison::sim ZLIB::ZLIB)
unison_add_test(sim_test SOURCES sim_test.cpp DEPS unison::sim)
