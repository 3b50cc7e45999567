# unison::logio: rcg game logs and rcl text logs, plain or gzip: streaming visitor readers, writers.
unison_add_library(logio
  SOURCES src/text_file.cpp src/rcg.cpp src/rcl.cpp
  DEPS unison::base unison::protocol
  PRIVATE_DEPS ZLIB::ZLIB)
