# learning/: data sets from simulated episodes, the RPROP trainer and evaluation (see README.md).
unison_add_library(learning SOURCES src/dataset.cpp src/rprop.cpp src/trainer.cpp src/projector_data.cpp src/dynamics_data.cpp
                   DEPS unison::nn unison::base unison::predictor unison::skills unison::sim Eigen3::Eigen
                   PRIVATE_DEPS Threads::Threads)
# build/bin/unison-train: regenerates the data and the weights of P (and Δ) in one command.
unison_add_executable(unison-train SOURCES app/unison_train.cpp
                      DEPS unison::learning unison::predictor unison::cli fmt::fmt)
