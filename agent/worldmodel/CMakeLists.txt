unison_add_library(worldmodel SOURCES src/localization.cpp src/world_model.cpp src/say_codec.cpp
                   DEPS unison::base unison::geom unison::model unison::protocol unison::sim
                   PRIVATE_DEPS Ceres::ceres Eigen3::Eigen)
