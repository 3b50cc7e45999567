unison_add_library(formation SOURCES src/delaunay.cpp src/formation.cpp
                   DEPS unison::base unison::geom)
