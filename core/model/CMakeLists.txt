unison_add_library(model SOURCES src/params.cpp src/pitch.cpp src/task.cpp DEPS unison::base unison::geom)
