// FreeKickRef-like handling of set plays: clearance, taking, goal kick exit, free kick fault.
#include <algorithm>
#include <cmath>

#include "unison/model/pitch.hpp"
#include "unison/server/match.hpp"
#include "unison/server/referee.hpp"

namespace unison::server {
namespace {

bool is_goal_kick(PlayMode m) { return m == PlayMode::GoalKickLeft || m == PlayMode::GoalKickRight; }

/// Moves players of `side` out of `area` across its nearest edge (plus player_size), as the
/// goal-kick clearance does ((45,20) in the right area -> (45,20.46)).
void clear_area(Match& m, Side side, const Rect& area) {
  const double size = m.params().player_size;
  for (auto& p : m.players()) {
    if (!p.enabled || p.id.side != side || !area.contains(p.pos)) continue;
    const double to_top = p.pos.y - area.min.y;
    const double to_bottom = area.max.y - p.pos.y;
    const double to_field = side_sign(opposite(side)) > 0 ? p.pos.x - area.min.x : area.max.x - p.pos.x;
    const double best = std::min({to_top, to_bottom, to_field});
    if (best == to_top) p.pos.y = area.min.y - size;
    else if (best == to_bottom) p.pos.y = area.max.y + size;
    else p.pos.x = side_sign(opposite(side)) > 0 ? area.min.x - size : area.max.x + size;
  }
}

}  // namespace

void SetPlayRule::analyse(Match& m) {
  const PlayMode mode = m.mode();
  if (!is_set_play(mode)) return;
  const Side favoured = mode_side(mode);
  const Side other = opposite(favoured);
  if (is_goal_kick(mode)) {
    const Rect area = Pitch::penalty_area(favoured);
    if (goal_kick_taken_ && !area.contains(m.ball().pos)) {
      m.change_mode(PlayMode::PlayOn);
      return;
    }
    clear_area(m, other, area);
    return;
  }
  m.clear_players_from_ball(other, ServerParams::kKickOffClearDistance);
}

void SetPlayRule::kick_taken(Match& m, const PlayerState& kicker) {
  const PlayMode mode = m.mode();
  if (is_set_play(mode)) {
    if (kicker.id.side != mode_side(mode)) return;
    if (is_goal_kick(mode)) {
      goal_kick_taken_ = true;
      taker_ = kicker.id;
      taker_dashed_ = false;
      return;
    }
    // Kick-offs are not free kicks: no fault for touching twice.
    const bool kick_off = mode == PlayMode::KickOffLeft || mode == PlayMode::KickOffRight;
    m.change_mode(PlayMode::PlayOn);
    if (!kick_off) {
      taker_ = kicker.id;
      taker_dashed_ = false;
    }
    return;
  }
  if (mode != PlayMode::PlayOn || !taker_) return;
  if (kicker.id == *taker_ && taker_dashed_ && m.params().free_kick_faults) {
    const Side s = kicker.id.side;
    taker_.reset();
    m.change_mode(sided(PlayMode::FreeKickFaultLeft, s));
    return;
  }
  if (kicker.id != *taker_) taker_.reset();
}

void SetPlayRule::ball_touched(Match&, const PlayerState& p) {
  if (taker_ && p.id != *taker_) taker_.reset();
}

void SetPlayRule::player_dashed(Match&, const PlayerState& p) {
  if (taker_ && p.id == *taker_) taker_dashed_ = true;
}

void SetPlayRule::mode_changed(Match&, PlayMode m) {
  if (m != PlayMode::PlayOn) taker_.reset();
  goal_kick_taken_ = false;
}

}  // namespace unison::server
