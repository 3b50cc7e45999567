// Drop ball: set plays not taken in time (FreeKickRef timeout) and a stuck ball (BallStuckRef).
#include "unison/server/match.hpp"
#include "unison/server/referee.hpp"

namespace unison::server {
namespace {

/// The set plays rcssserver drops the ball on when not taken in time: all but the kick-off.
bool times_out(PlayMode m) {
  return is_set_play(m) && m != PlayMode::KickOffLeft && m != PlayMode::KickOffRight;
}

void drop_ball(Match& m) {
  m.change_mode(PlayMode::DropBall);
  m.clear_players_from_ball(Side::Left, ServerParams::kKickOffClearDistance);
  m.clear_players_from_ball(Side::Right, ServerParams::kKickOffClearDistance);
  m.place_ball(m.ball().pos);
  m.change_mode(PlayMode::PlayOn);
}

}  // namespace

void DropBallRule::analyse(Match& m) {
  const auto& sp = m.params();
  if (times_out(m.mode())) {
    if (sp.drop_ball_time > 0 && m.mode_age() >= sp.drop_ball_time) drop_ball(m);
    return;
  }
  if (m.mode() != PlayMode::PlayOn || sp.drop_ball_time <= 0) return;
  if (!anchor_ || anchor_->dist(m.ball().pos) > sp.ball_stuck_area) {
    anchor_ = m.ball().pos;
    anchor_time_ = m.time();
    return;
  }
  if (m.time() - anchor_time_ >= sp.drop_ball_time) drop_ball(m);
}

}  // namespace unison::server
