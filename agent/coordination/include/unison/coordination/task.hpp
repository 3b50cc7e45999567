#pragma once
// The paper's actions as the coordination uses them: the one Task of core/model (whose names are
// the decision log's `task` values) plus what only the assignment needs to know about them.

#include <string_view>

#include "unison/model/task.hpp"

namespace unison::coordination {

using Task = unison::Task;
using unison::is_ball_handling;
using unison::parse_task;
using unison::task_name;

/// Tasks a robot can only do when it controls the ball.
bool needs_ball(Task t);

/// The situation that selects the priority list.
enum class Phase { Offense, Defense, OurSetPlay, OppSetPlay };
std::string_view phase_name(Phase p);

}  // namespace unison::coordination
