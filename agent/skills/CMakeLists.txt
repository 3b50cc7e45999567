# unison::skills: pure low-level skills (turn, dash, intercept, kick, dribble, ...) on core/sim.
unison_add_library(skills SOURCES src/skills.cpp src/kick.cpp
                   DEPS unison::sim unison::model unison::geom unison::base)
