# unison::predictor: the neural projector P (features, weight file, cycles_to_reach, eq. 8) and
# the go-to-state driver whose cycle counts P learns, and the learned dynamics Δ (eq. 6).
unison_add_library(predictor SOURCES src/features.cpp src/projector.cpp src/drive.cpp src/dynamics.cpp
                   DEPS unison::nn unison::skills unison::sim unison::model unison::geom unison::base)
