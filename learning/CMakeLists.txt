# learning/: data sets from simulated episodes, the RPROP trainer and evaluation (see README.md).
unison_add_library(learning SOURCES src/dataset.cpp src/rprop.cpp src/trainer.cpp
                   DEPS unison::nn unison::base Eigen3::Eigen)
