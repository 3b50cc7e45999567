unison_add_test(localization_test SOURCES localization_test.cpp DEPS unison::worldmodel unison::test_support)
