#pragma once
// The paper's actions (section 4: A = {shoot2goal, pass2player, dribble, receive_pass, go2ball,
// offer4pass, gohome} in simulation, plus clear_ball and get_unstuck of the real robots) and the
// defensive/goalie/set-play actions a complete team needs. The names are the decision log's
// `task` values (agent/decision-log.md); the agent's coordination assigns them, the log tools
// count them.

#include <string_view>

#include "unison/base/expected.hpp"

namespace unison {

enum class Task {
  NoOperation,  ///< the algorithm's initial value (eq. 3): nothing assigned
  GetUnstuck,   ///< the only action feasible for a stuck robot
  Shoot2Goal,
  Pass2Player,  ///< partner: the receiver
  Dribble,
  ClearBall,
  Go2Ball,      ///< intercept the ball
  ReceivePass,  ///< partner: the passer
  Offer4Pass,
  Block,    ///< stand between the ball and our goal
  Mark,     ///< partner: none (the marked opponent is not a teammate); target: the marking point
  Goalie,   ///< goalie-only: guard the goal
  GoHome,   ///< formation home
  SetPlay,  ///< any non-play-on positioning or restart
};

/// The decision-log name ("go2ball", "pass2player", ...); "no_operation" for NoOperation.
std::string_view task_name(Task t);
/// Inverse of task_name; the error names the token.
Expected<Task> parse_task(std::string_view s);
/// go2ball, shoot2goal, pass2player, dribble, clear_ball: "going to / handling the ball", both for
/// the coordination's claims and for the paper's go2ball statistics (agent/decision-log.md).
bool is_ball_handling(Task t);

}  // namespace unison
