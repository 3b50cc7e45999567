unison_add_test(nn_test SOURCES mlp_test.cpp DEPS unison::nn)
