unison_add_library(model SOURCES src/params.cpp DEPS unison::base unison::geom)
