unison_add_library(sim
  SOURCES src/movement.cpp src/commands.cpp src/collisions.cpp src/world.cpp src/closed_form.cpp
  DEPS unison::model unison::base unison::geom)
