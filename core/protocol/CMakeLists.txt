# core/protocol: s-expression lexer and the typed rcssserver messages (parse and serialize, v15-v19).
unison_add_library(protocol
  SOURCES src/sexpr.cpp src/number.cpp src/server_messages.cpp src/client_messages.cpp src/monitor.cpp
  DEPS unison::base unison::model)
