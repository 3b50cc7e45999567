unison_add_test(agent_worldmodel_test SOURCES world_model_test.cpp say_codec_test.cpp
                DEPS unison::worldmodel unison::protocol unison::logio)
