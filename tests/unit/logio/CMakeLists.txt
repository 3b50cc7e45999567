unison_add_test(logio_test
  SOURCES monitor_test.cpp rcg_test.cpp rcl_test.cpp text_file_test.cpp json_line_test.cpp
          decision_record_test.cpp
  DEPS unison::logio nlohmann_json::nlohmann_json)
