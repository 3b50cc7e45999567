// TouchRef's out-of-field part: kick-in, corner kick, goal kick, drop ball for an untouched ball.
#include <algorithm>
#include <cmath>

#include "unison/model/pitch.hpp"
#include "unison/server/match.hpp"
#include "unison/server/referee.hpp"

namespace unison::server {

void OutOfFieldRule::analyse(Match& m) {
  const PlayMode mode = m.mode();
  // A set play becomes play_on with the kick that takes it, so only play_on can send it out.
  if (mode != PlayMode::PlayOn) return;
  const auto& sp = m.params();
  const Vec2 b = m.ball().pos;
  const Vec2 a = m.prev_ball_pos();
  const double lim_x = Pitch::kHalfLength + sp.ball_size;
  const double lim_y = Pitch::kHalfWidth + sp.ball_size;
  const bool over_goal_line = std::fabs(b.x) > lim_x;
  const bool over_touch_line = std::fabs(b.y) > lim_y;
  if (!over_goal_line && !over_touch_line) return;
  const auto toucher = m.last_toucher();

  // Which line was crossed first: compare the fractions of the step at which each was crossed.
  auto crossing = [](double from, double to, double lim) {
    const double l = to > 0 ? lim : -lim;
    if (std::fabs(from) > lim || to == from) return 0.0;
    return (l - from) / (to - from);
  };
  const bool touch_first =
      over_touch_line && (!over_goal_line || crossing(a.y, b.y, lim_y) <= crossing(a.x, b.x, lim_x));

  if (touch_first) {
    const double f = crossing(a.y, b.y, lim_y);
    const double x = std::clamp(a.x + (b.x - a.x) * f, -Pitch::kHalfLength, Pitch::kHalfLength);
    const double y = (b.y > 0 ? 1.0 : -1.0) * Pitch::kHalfWidth;
    m.place_ball(Vec2{x, y});
    if (!toucher) {
      // rcssserver 19: a ball nobody touched gives a drop ball, not a kick-in.
      m.change_mode(PlayMode::DropBall);
      m.change_mode(PlayMode::PlayOn);
      return;
    }
    m.change_mode(sided(PlayMode::KickInLeft, opposite(toucher->side)));
    return;
  }
  // Goal line outside the goal (GoalRule runs first and handles the goal mouth).
  const Side defender = b.x < 0 ? Side::Left : Side::Right;
  const Side attacker = opposite(defender);
  if (toucher && toucher->side == defender) {
    m.place_ball(Pitch::corner_kick_spot(b, sp.ckick_margin));
    m.change_mode(sided(PlayMode::CornerKickLeft, attacker));
  } else {
    m.place_ball(Pitch::goal_kick_spot(b));
    m.change_mode(sided(PlayMode::GoalKickLeft, defender));
  }
}

}  // namespace unison::server
