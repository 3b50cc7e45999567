unison_add_test(agent_app_test SOURCES player_client_test.cpp
                DEPS unison::player_client unison::net unison::logio nlohmann_json::nlohmann_json Threads::Threads)
