#pragma once
// Small pitch tests the coordination shares with the decision's own rules (agent/decision):
// kept together here so that both can use one version of each.

#include <algorithm>
#include <cmath>
#include <span>

#include "unison/coordination/team_view.hpp"
#include "unison/model/pitch.hpp"

namespace unison::coordination {

/// p moved inside the field lines by `margin` [m] (a negative margin allows that far outside).
inline Vec2 clamp_field(Vec2 p, double margin) {
  p.x = std::clamp(p.x, -Pitch::kHalfLength + margin, Pitch::kHalfLength - margin);
  p.y = std::clamp(p.y, -Pitch::kHalfWidth + margin, Pitch::kHalfWidth - margin);
  return p;
}

/// Our goal kick, or our free kick with the ball in our penalty area within 6 m of the goal line
/// (taken like one): only the goalie kicks it.
inline bool goal_kick_ours(const TeamView& v) {
  return v.mode == sided(PlayMode::GoalKickLeft, v.side) ||
         (v.mode == sided(PlayMode::FreeKickLeft, v.side) &&
          Pitch::penalty_area(v.side).contains(v.ball.pos) &&
          std::fabs(v.ball.pos.x) > Pitch::kHalfLength - 6.0);
}

/// An opponent blocks the pass from `ball` to `receiver` (`dist` [m] apart): it is within `width`
/// plus `growth` per metre along the line of it, between the kick and 1 m beyond the receiver.
inline bool pass_lane_blocked(std::span<const Opponent> opps, const Vec2& ball, const Vec2& receiver,
                              double dist, double width, double growth) {
  const Vec2 dir = (receiver - ball) / dist;
  for (const auto& o : opps) {
    const Vec2 rel = o.pos - ball;
    const double along = rel.dot(dir);
    if (along < 0.0 || along > dist + 1.0) continue;
    if (std::fabs(rel.cross(dir)) < width + growth * along) return true;
  }
  return false;
}

}  // namespace unison::coordination
