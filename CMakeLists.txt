cmake_minimum_required(VERSION 3.25)
project(Unison VERSION 0.1.0 LANGUAGES CXX)

# Unison: a RoboCup Soccer Simulation 2D team, its bundled server, learning code and log tools.
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(UNISON_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(UNISON_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(UNISON_TESTS "Build the tests" ON)
option(UNISON_BENCH "Build the benchmarks" ON)
option(UNISON_TCMALLOC "Link the match processes with gperftools' tcmalloc_minimal when installed" ON)

include(cmake/UnisonHelpers.cmake)

# Debug information is most of a build's disk: zlib-compressed debug sections take build/ from
# 2.0 to 0.8 GB (a whole .ci/run from 5.1 to 3.2 GB) at no measurable build time, which matters
# where a CI machine's disk is short (gdb reads them as they are).
include(CheckCXXCompilerFlag)
include(CheckLinkerFlag)
check_cxx_compiler_flag(-gz UNISON_CXX_HAS_GZ)
check_linker_flag(CXX -gz UNISON_LINKER_HAS_GZ)
if(UNISON_CXX_HAS_GZ AND UNISON_LINKER_HAS_GZ)
  add_compile_options(-gz)
  add_link_options(-gz)
endif()

find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
# The player and the server allocate many small, short-lived blocks every cycle (Ceres problems,
# views, messages): tcmalloc's thread caches take ~7% fewer instructions per player cycle than
# glibc malloc (callgrind, agent_bench PlayerCycle/1). Not with the sanitizers (they own malloc).
set(UNISON_MALLOC_LIB "")
if(UNISON_TCMALLOC AND NOT UNISON_SANITIZE AND NOT UNISON_FUZZ)
  find_library(TCMALLOC_MINIMAL_LIB tcmalloc_minimal)
  if(TCMALLOC_MINIMAL_LIB)
    set(UNISON_MALLOC_LIB "${TCMALLOC_MINIMAL_LIB}")
  else()
    message(STATUS "tcmalloc_minimal not found (libgoogle-perftools-dev): glibc malloc")
  endif()
endif()
if(UNISON_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
endif()
if(UNISON_BENCH)
  find_package(benchmark REQUIRED)
endif()

# The real-server recordings the tests replay live in the tree (tests/fixtures/README.md), so that
# a clone in any folder passes its tests.
set(UNISON_FIXTURES_DIR "${CMAKE_SOURCE_DIR}/tests/fixtures")

add_subdirectory(core)
foreach(dir agent server-mini learning tools)
  if(EXISTS ${CMAKE_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
# tests/ also holds the benchmarks and fuzzers, each switched by its own option.
add_subdirectory(tests)
