unison_add_test(cli_test SOURCES options_test.cpp DEPS unison::cli)
