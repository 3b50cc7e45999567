unison_add_test(formation_test SOURCES formation_test.cpp delaunay_test.cpp DEPS unison::formation)
