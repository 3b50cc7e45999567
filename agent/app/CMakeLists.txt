# The player program: the UDP client loop (library unison::player_client, testable over the
# in-memory transport) and build/bin/unison-player.
unison_add_library(player_client SOURCES src/player_client.cpp src/decision_log.cpp src/world_model_replay.cpp
                   DEPS unison::decision unison::worldmodel unison::protocol unison::net unison::logio unison::base
                   PRIVATE_DEPS nlohmann_json::nlohmann_json)
unison_add_executable(unison-player SOURCES src/main.cpp
                      DEPS unison::player_client unison::cli)
target_compile_definitions(unison-player PRIVATE UNISON_DEFAULT_FORMATIONS="${CMAKE_SOURCE_DIR}/formations"
                                                UNISON_DEFAULT_MODELS="${CMAKE_SOURCE_DIR}/learning/models")
# Offline replay of a player's world model on its recorded datagrams (--transcript).
unison_add_executable(unison-wmreplay SOURCES src/wm_replay.cpp
                      DEPS unison::player_client unison::logio)
