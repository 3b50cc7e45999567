# unison::logio: rcg game logs, rcl text logs and the players' decision logs, plain or gzip:
# streaming visitor readers, writers.
unison_add_library(logio
  SOURCES src/text_file.cpp src/rcg.cpp src/rcl.cpp src/decision_record.cpp
  DEPS unison::base unison::model unison::protocol fmt::fmt
  PRIVATE_DEPS ZLIB::ZLIB nlohmann_json::nlohmann_json)
