unison_add_test(geom_test SOURCES geom_test.cpp DEPS unison::geom)
