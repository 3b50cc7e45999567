# unison::decision: the per-cycle choice of commands from the world model. The Brain does what
# every strategy shares; the strategies (paper, default, solo) one file each; the skill calls
# (execution) and what a player says (say_policy) one place each.
unison_add_library(decision SOURCES src/brain.cpp src/decision.cpp src/strategy.cpp src/situation.cpp
                   src/execution.cpp src/say_policy.cpp src/default_strategy.cpp src/solo_strategy.cpp
                   src/paper_strategy.cpp
                   DEPS unison::coordination unison::predictor unison::worldmodel unison::skills unison::formation
                        unison::sim unison::model)
