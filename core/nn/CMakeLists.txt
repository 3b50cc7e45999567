unison_add_library(nn SOURCES src/mlp.cpp src/model.cpp src/float_mlp.cpp DEPS unison::base Eigen3::Eigen PRIVATE_DEPS fmt::fmt)
