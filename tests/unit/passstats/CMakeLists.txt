unison_add_test(passstats_test
  SOURCES passstats_test.cpp
  DEPS unison::passstats unison::logstats unison::logio)
# Some tests run the programs themselves.
target_compile_definitions(passstats_test PRIVATE UNISON_PASSSTATS_BIN="$<TARGET_FILE:unison-passstats>"
                                                  UNISON_RUNSUMMARY_BIN="$<TARGET_FILE:unison-runsummary>")
add_dependencies(passstats_test unison-passstats unison-runsummary)

# scripts/comm_table.py (the experiment's tables and plot), standard-library Python.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME comm_table_test
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/comm_table_test.py ${CMAKE_SOURCE_DIR})
  set_tests_properties(comm_table_test PROPERTIES LABELS unit)
endif()
