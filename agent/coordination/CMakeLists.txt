# unison::coordination: the paper's cooperative action selection (Buck, Schmitt, Beetz): team
# views and mental simulation, priority lists, feasibility F (eq. 2), the greedy assignment
# (eq. 3-5) with the neural projector P as cost and eq. 8 detours, the optimal assignment (eq. 1),
# stuck detection with Δ, dead teammates and the speaking schedule.
unison_add_library(coordination SOURCES src/task.cpp src/assignment.cpp src/team_view.cpp src/pitch_rules.cpp src/cost_model.cpp
                   src/situation.cpp src/feasibility.cpp src/pass_search.cpp src/priority_list.cpp
                   src/slot_costs.cpp src/team_assignment.cpp src/monitor.cpp src/coordinator.cpp
                   DEPS unison::predictor unison::worldmodel unison::formation unison::skills unison::sim
                        unison::model unison::geom unison::base)
