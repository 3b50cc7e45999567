# The online coach: heterogeneous player types for the roles (library unison::coach, testable
# over the in-memory transport) and build/bin/unison-coach.
unison_add_library(coach SOURCES src/type_assignment.cpp src/coach_client.cpp
                   DEPS unison::formation unison::sim unison::protocol unison::net unison::model unison::base
                   PRIVATE_DEPS nlohmann_json::nlohmann_json)
unison_add_executable(unison-coach SOURCES src/main.cpp
                      DEPS unison::coach unison::cli)
target_compile_definitions(unison-coach PRIVATE UNISON_DEFAULT_FORMATIONS="${CMAKE_SOURCE_DIR}/formations")
