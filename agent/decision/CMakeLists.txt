# unison::decision: the per-cycle choice of commands from the world model (paper, default and solo
# play); the paper strategy executes the tasks agent/coordination assigns.
unison_add_library(decision SOURCES src/brain.cpp src/situation.cpp src/paper.cpp
                   DEPS unison::coordination unison::predictor unison::worldmodel unison::skills unison::formation
                        unison::sim unison::model)
