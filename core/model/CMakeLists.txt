unison_add_library(model SOURCES src/params.cpp src/pitch.cpp DEPS unison::base unison::geom)
