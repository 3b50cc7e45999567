unison_add_test(protocol_test
  SOURCES sexpr_test.cpp transcript_test.cpp roundtrip_test.cpp
  DEPS unison::protocol unison::logio)
