unison_add_test(server_options_test SOURCES options_test.cpp DEPS unison::server)
unison_add_test(server_referee_test SOURCES referee_test.cpp DEPS unison::server)
unison_add_test(server_session_test SOURCES session_test.cpp DEPS unison::server)
unison_add_test(server_server_test SOURCES server_test.cpp DEPS unison::server unison::net ZLIB::ZLIB)
