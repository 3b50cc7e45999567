# core/protocol: lexer + every message parser (seeds in seeds/protocol_fuzz/).
unison_add_fuzzer(protocol_fuzz SOURCES protocol_fuzz.cpp DEPS unison::protocol)
