# One helper per kind of target, so that every library gets the same standard, warnings and layout.

set(UNISON_WARNINGS -Wall -Wextra -Wpedantic -Wshadow)

function(unison_target_defaults target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${target} PRIVATE ${UNISON_WARNINGS})
  if(UNISON_SANITIZE)
    target_compile_options(${target} PUBLIC -fsanitize=address,undefined -fno-omit-frame-pointer
                                            -fno-sanitize-recover=undefined)
    target_link_options(${target} PUBLIC -fsanitize=address,undefined)
  endif()
  if(UNISON_FUZZ)
    # Instrument every library for coverage, so the fuzzers are guided by the code they test.
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
    target_link_options(${target} PUBLIC -fsanitize=address,undefined)
  endif()
endfunction()

# unison_add_library(<name> SOURCES ... [DEPS ...] [PRIVATE_DEPS ...])
# Creates unison_<name> with alias unison::<name>; public headers live in <dir>/include/unison/<name>/.
function(unison_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  if(ARG_SOURCES)
    add_library(unison_${name} STATIC ${ARG_SOURCES})
    target_include_directories(unison_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                              PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_link_libraries(unison_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
    unison_target_defaults(unison_${name})
  else()
    add_library(unison_${name} INTERFACE)
    target_include_directories(unison_${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(unison_${name} INTERFACE ${ARG_DEPS})
    target_compile_features(unison_${name} INTERFACE cxx_std_20)
  endif()
  add_library(unison::${name} ALIAS unison_${name})
endfunction()

# unison_add_executable(<name> SOURCES ... DEPS ...): build/bin/<name>
function(unison_add_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  if(UNISON_MALLOC_LIB)  # (CMakeLists.txt: tcmalloc_minimal when installed)
    target_link_libraries(${name} PRIVATE ${UNISON_MALLOC_LIB})
  endif()
  unison_target_defaults(${name})
endfunction()

# unison_add_test(<name> SOURCES ... DEPS ... [LABELS ...]): a GoogleTest binary registered with CTest
# (label "unit" unless given: the sanitizer pass runs the "unit" label).
function(unison_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest unison_gtest_main)
  target_compile_definitions(${name} PRIVATE UNISON_FIXTURES_DIR="${UNISON_FIXTURES_DIR}"
                                             UNISON_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  unison_target_defaults(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  # tests/support/src/gtest_main.cpp exits 77 when every test of the binary was skipped.
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}" SKIP_RETURN_CODE 77)
endfunction()

# unison_add_benchmark(<name> SOURCES ... DEPS ...): a Google Benchmark binary in build/bench.
function(unison_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  if(NOT UNISON_BENCH)
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE UNISON_FIXTURES_DIR="${UNISON_FIXTURES_DIR}"
                                             UNISON_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  unison_target_defaults(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endfunction()

# unison_add_fuzzer(<name> SOURCES ... DEPS ...): a libFuzzer target (only with UNISON_FUZZ and clang).
function(unison_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  if(NOT UNISON_FUZZ)
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  unison_target_defaults(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  # `cmake --build ... --target fuzzers` builds every fuzzer and only what they need.
  if(NOT TARGET fuzzers)
    add_custom_target(fuzzers)
  endif()
  add_dependencies(fuzzers ${name})
endfunction()
