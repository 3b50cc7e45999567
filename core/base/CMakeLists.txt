unison_add_library(base SOURCES src/logger.cpp src/rng.cpp DEPS fmt::fmt)
