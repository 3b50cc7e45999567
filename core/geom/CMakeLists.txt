unison_add_library(geom DEPS Eigen3::Eigen)
