#include "unison/coordination/pitch_rules.hpp"

#include <cmath>

#include "unison/model/pitch.hpp"

namespace unison::coordination {

bool goalie_restart(PlayMode mode, Side side, Vec2 ball) {
  return mode == sided(PlayMode::GoalKickLeft, side) ||
         (mode == sided(PlayMode::FreeKickLeft, side) && Pitch::penalty_area(side).contains(ball) &&
          std::fabs(ball.x) > Pitch::kHalfLength - kGoalieFreeKickDepth);
}

PassLane::PassLane(Vec2 from, Vec2 to, LaneShape shape)
    : from_(from), length_(to.dist(from)), dir_((to - from) / length_), shape_(shape) {}

bool PassLane::blocked_by(Vec2 opp) const {
  const Vec2 rel = opp - from_;
  const double along = rel.dot(dir_);
  if (along < 0.0 || along > length_ + shape_.beyond) return false;
  return std::fabs(rel.cross(dir_)) < shape_.width + shape_.growth * along;
}

}  // namespace unison::coordination
