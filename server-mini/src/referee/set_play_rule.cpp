// FreeKickRef-like handling of set plays: clearance, taking, goal kick exit, free kick fault.
#include <algorithm>
#include <cmath>

#include "referee_geometry.hpp"
#include "unison/model/pitch.hpp"
#include "unison/server/match.hpp"
#include "unison/server/referee.hpp"

namespace unison::server {
namespace {

bool is_goal_kick(PlayMode m) { return m == PlayMode::GoalKickLeft || m == PlayMode::GoalKickRight; }
bool is_indirect(PlayMode m) { return m == PlayMode::IndFreeKickLeft || m == PlayMode::IndFreeKickRight; }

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
    if (best == to_top)
      p.pos.y = area.min.y - size;
    else if (best == to_bottom)
      p.pos.y = area.max.y + size;
    else
      p.pos.x = side_sign(opposite(side)) > 0 ? area.min.x - size : area.max.x + size;
  }
}

/// The defenders of a (non-goal-kick) set play are kept 9.15 m from the ball.
void clear_defenders(Match& m, PlayMode mode) {
  m.clear_players_from_ball(opposite(mode_side(mode)), ServerParams::kKickOffClearDistance,
                            is_indirect(mode));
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
  m.place_players_in_field();
  clear_defenders(m, mode);
}

void SetPlayRule::call_fault(Match& m, Side side) {
  // callFreeKickFault: the ball stays where it is, but out of the offender's penalty area.
  taker_.reset();
  m.place_ball(refgeom::move_out_of_penalty(side, refgeom::truncate_to_pitch(m.ball().pos)));
  m.change_mode(sided(PlayMode::FreeKickFaultLeft, side));
}

void SetPlayRule::kick_taken(Match& m, const PlayerState& kicker, double) {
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
  if (kicker.id == *taker_ && taker_dashed_ && m.params().free_kick_faults)
    return call_fault(m, kicker.id.side);
  if (kicker.id != *taker_) taker_.reset();
}

void SetPlayRule::ball_touched(Match& m, const PlayerState& p) {
  if (!taker_) return;
  if (p.id != *taker_) {
    taker_.reset();
    return;
  }
  // The taker ran into the ball after dashing: a fault too (a mere collision without a dash is not).
  if (m.mode() == PlayMode::PlayOn && taker_dashed_ && m.params().free_kick_faults) call_fault(m, p.id.side);
}

void SetPlayRule::player_dashed(Match&, const PlayerState& p) {
  if (taker_ && p.id == *taker_) taker_dashed_ = true;
}

void SetPlayRule::mode_changed(Match& m, PlayMode pm) {
  if (pm != PlayMode::PlayOn) taker_.reset();
  goal_kick_taken_ = false;
  // FreeKickRef::playModeChange clears the defenders at once (a free kick after a catch, an
  // indirect free kick after a back pass: the goalie ends on its goal line).
  if (is_set_play(pm) && !is_goal_kick(pm)) clear_defenders(m, pm);
}

}  // namespace unison::server
