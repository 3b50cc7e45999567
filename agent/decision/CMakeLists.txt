# unison::decision: the per-cycle choice of commands from the world model (default and solo play).
unison_add_library(decision SOURCES src/brain.cpp src/situation.cpp
                   DEPS unison::worldmodel unison::skills unison::formation unison::sim unison::model)
