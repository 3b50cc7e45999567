unison_add_test(skills_test SOURCES skills_test.cpp DEPS unison::skills unison::sim)
