# core/protocol: lexer + every message parser (seeds in seeds/protocol_fuzz/).
unison_add_fuzzer(protocol_fuzz SOURCES protocol_fuzz.cpp DEPS unison::protocol)
# server-mini: every port's command handling (seeds in seeds/server_fuzz/).
unison_add_fuzzer(server_fuzz SOURCES server_fuzz.cpp DEPS unison::server unison::net)
