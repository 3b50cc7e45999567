unison_add_test(agent_worldmodel_test SOURCES world_model_test.cpp say_codec_test.cpp
                DEPS unison::worldmodel unison::protocol unison::logio)
unison_add_test(ball_filter_test SOURCES ball_filter_test.cpp DEPS unison::worldmodel unison::server)
