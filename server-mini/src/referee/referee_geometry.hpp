#pragma once
// Where the referee puts the ball (rcssserver Referee's helpers, in our words): the pitch, the
// penalty and goal areas of each side, and the moves out of them. Private to src/referee/.

#include <algorithm>
#include <cmath>

#include "unison/geom/vec2.hpp"
#include "unison/model/pitch.hpp"

namespace unison::server::refgeom {

inline constexpr double kEps = 1.0e-10;  ///< rcssserver's EPS for "just outside"

/// Clamps a position onto the pitch (not its margin).
inline Vec2 truncate_to_pitch(Vec2 p) {
  p.x = std::clamp(p.x, -Pitch::kHalfLength, Pitch::kHalfLength);
  p.y = std::clamp(p.y, -Pitch::kHalfWidth, Pitch::kHalfWidth);
  return p;
}

/// True if the ball at p is at least partly inside `side`'s penalty area (Neutral: either); the
/// area is grown by ball_size on every edge (FIFA: a ball touching the line is in).
inline bool in_penalty_area(Side side, Vec2 p, double ball_size) {
  auto in = [&](double sign) {
    const double inner = Pitch::kHalfLength - Pitch::kPenaltyAreaLength - ball_size;
    const double outer = Pitch::kHalfLength + ball_size;
    const double x = p.x * sign;  // distance towards that goal
    return x >= inner && x <= outer && std::fabs(p.y) <= Pitch::kPenaltyAreaHalfWidth + ball_size;
  };
  if (side != Side::Right && in(-1.0)) return true;
  if (side != Side::Left && in(1.0)) return true;
  return false;
}

/// A ball inside `side`'s penalty area (Neutral: either) is moved just outside it: onto the
/// area's front line and to its nearer long side (Referee::moveOutOfPenalty).
inline Vec2 move_out_of_penalty(Side side, Vec2 p) {
  auto out = [&](double sign) {
    const double front = Pitch::kHalfLength - Pitch::kPenaltyAreaLength;
    if (p.x * sign >= front && std::fabs(p.y) <= Pitch::kPenaltyAreaHalfWidth) {
      p.x = sign * (front - kEps);
      p.y = p.y > 0 ? Pitch::kPenaltyAreaHalfWidth + kEps : -Pitch::kPenaltyAreaHalfWidth - kEps;
    }
  };
  if (side != Side::Right) out(-1.0);
  if (side != Side::Left) out(1.0);
  return p;
}

/// A ball inside `side`'s goal area (Neutral: either) is moved onto the goal area's front line
/// (Referee::moveOutOfGoalArea).
inline Vec2 move_out_of_goal_area(Side side, Vec2 p) {
  auto out = [&](double sign) {
    const double front = Pitch::kHalfLength - Pitch::kGoalAreaLength;
    if (p.x * sign >= front && std::fabs(p.y) <= Pitch::kGoalAreaHalfWidth) p.x = sign * (front - kEps);
  };
  if (side != Side::Right) out(-1.0);
  if (side != Side::Left) out(1.0);
  return p;
}

/// The nearest point on the edge of the circle (c, r) from p (CArea::nearestEdge).
inline Vec2 circle_edge(Vec2 c, double r, Vec2 p) {
  Vec2 d = p - c;
  const double len = d.length();
  if (len < 1e-12) return Vec2{c.x + r, c.y};
  return c + d * (r / len);
}

}  // namespace unison::server::refgeom
