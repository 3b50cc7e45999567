// TouchRef's goal part and the after-goal wait.
#include <cmath>

#include "unison/model/pitch.hpp"
#include "unison/server/match.hpp"
#include "unison/server/referee.hpp"

namespace unison::server {

void GoalRule::analyse(Match& m) {
  const PlayMode mode = m.mode();
  if (mode == PlayMode::AfterGoalLeft || mode == PlayMode::AfterGoalRight) {
    // The goal was called in a step's analyse; rcssserver counts the following analyses and
    // kicks off when the count exceeds AFTER_GOAL_WAIT (goal_l at 7,0 -> kick_off_r at 7,51).
    if (m.mode_age() > kAfterGoalWait) m.kick_off(mode == PlayMode::AfterGoalLeft ? Side::Right : Side::Left);
    return;
  }
  if (mode != PlayMode::PlayOn) return;
  const auto& sp = m.params();
  const Vec2 b = m.ball().pos;
  if (std::fabs(b.x) <= Pitch::kHalfLength + sp.ball_size) return;
  // Where the ball crossed the goal line (interpolated from the previous position), so a fast
  // ball that ends beside the goal after crossing inside the mouth still counts.
  const Vec2 a = m.prev_ball_pos();
  double y = b.y;
  const double line = (b.x > 0 ? 1.0 : -1.0) * Pitch::kHalfLength;
  if (std::fabs(a.x) <= Pitch::kHalfLength && b.x != a.x) y = a.y + (b.y - a.y) * (line - a.x) / (b.x - a.x);
  if (std::fabs(y) >= sp.goal_width * 0.5) return;
  // Ball in the right goal: the left team scores.
  m.award_goal(b.x > 0 ? Side::Left : Side::Right);
}

}  // namespace unison::server
