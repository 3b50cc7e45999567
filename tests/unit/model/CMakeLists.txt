unison_add_test(model_test SOURCES params_test.cpp pitch_test.cpp view_test.cpp DEPS unison::model unison::protocol unison::test_support)
