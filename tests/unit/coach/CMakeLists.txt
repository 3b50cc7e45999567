unison_add_test(coach_test SOURCES type_assignment_test.cpp coach_client_test.cpp
                DEPS unison::coach unison::net unison::logio unison::protocol nlohmann_json::nlohmann_json Threads::Threads)
