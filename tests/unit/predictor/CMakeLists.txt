unison_add_test(predictor_test SOURCES features_test.cpp drive_test.cpp projector_test.cpp dynamics_test.cpp
                DEPS unison::predictor unison::learning unison::sim)
