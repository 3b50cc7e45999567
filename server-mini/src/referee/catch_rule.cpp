// CatchRef: the goalie's free kick after a catch, catch faults and back passes.
#include "referee_geometry.hpp"
#include "unison/server/match.hpp"
#include "unison/server/referee.hpp"

namespace unison::server {
namespace {

bool after_goal_or_over(PlayMode pm) {
  return pm == PlayMode::AfterGoalLeft || pm == PlayMode::AfterGoalRight || pm == PlayMode::TimeOver;
}

/// callCatchFault: the ball where it was, moved out of the goalie's penalty area.
void call_catch_fault(Match& m, Side side) {
  const Vec2 pos = refgeom::move_out_of_penalty(side, refgeom::truncate_to_pitch(m.ball().pos));
  m.place_ball(pos);  // releases the ball
  m.change_mode(sided(PlayMode::CatchFaultLeft, side));
}

/// callBackPass: the ball where it was, moved out of the goalie's goal area.
void call_back_pass(Match& m, Side side) {
  const Vec2 pos = refgeom::move_out_of_goal_area(side, refgeom::truncate_to_pitch(m.ball().pos));
  m.place_ball(pos);
  m.change_mode(sided(PlayMode::BackPassLeft, side));
}

}  // namespace

void CatchRule::kick_taken(Match& m, const PlayerState& kicker, double) {
  (kicker.id.side == Side::Left ? left_touched_ : right_touched_) = true;
  if (left_touched_ && right_touched_) {
    // Both sides played the ball in this cycle: nobody's deliberate pass.
    clear_passers();
    return;
  }
  if (last_passer_ != kicker.id) {
    before_last_passer_ = last_passer_;
    last_passer_ = kicker.id;
  }
  last_passer_time_ = m.event_time();
}

void CatchRule::ball_touched(Match&, const PlayerState& p) {
  // A touch alone never makes a back pass, but both sides touching cancels the pass.
  (p.id.side == Side::Left ? left_touched_ : right_touched_) = true;
  if (left_touched_ && right_touched_) clear_passers();
}

bool CatchRule::back_pass(const Match& m, const PlayerState& goalie, bool punched) const {
  if (!m.params().back_passes || after_goal_or_over(m.mode()) || !last_passer_) return false;
  if (last_passer_->side != goalie.id.side) return false;
  // The goalie's own kick after an opponent's is no back pass.
  if (*last_passer_ == goalie.id && before_last_passer_ && before_last_passer_->side != goalie.id.side)
    return false;
  const bool same_cycle = m.event_time() == last_passer_time_;
  if (punched) return !same_cycle;  // ballPunched: any teammate's earlier kick
  // Kick and catch in the same cycle, with no teammate's pass before it.
  if (same_cycle && (!before_last_passer_ || before_last_passer_->side != goalie.id.side)) return false;
  return true;
}

void CatchRule::ball_caught(Match& m, const PlayerState& goalie) {
  if (is_penalty_mode(m.mode())) return;
  const Side side = goalie.id.side;
  const double bs = m.params().ball_size;
  if (!after_goal_or_over(m.mode()) && !refgeom::in_penalty_area(side, m.ball().pos, bs)) {
    call_catch_fault(m, side);
    return;
  }
  if (back_pass(m, goalie, false)) {
    clear_passers();
    call_back_pass(m, side);
    return;
  }
  clear_passers();
  // awardFreeKick: the goalie's side, the ball where it is (out of the opponents' area).
  m.place_ball(refgeom::move_out_of_penalty(opposite(side), refgeom::truncate_to_pitch(m.ball().pos)));
  m.change_mode(sided(PlayMode::FreeKickLeft, side));
}

void CatchRule::ball_punched(Match& m, const PlayerState& goalie) {
  if (is_penalty_mode(m.mode())) return;
  const Side side = goalie.id.side;
  if (!after_goal_or_over(m.mode()) && !refgeom::in_penalty_area(side, m.ball().pos, m.params().ball_size)) {
    call_catch_fault(m, side);
    return;
  }
  if (back_pass(m, goalie, true)) {
    clear_passers();
    call_back_pass(m, side);
    return;
  }
  // rcssserver keeps the pass record when the back-pass test declines (return before clearing).
  if (!(m.params().back_passes && !after_goal_or_over(m.mode()) && last_passer_ &&
        last_passer_->side == side && m.event_time() != last_passer_time_))
    clear_passers();
}

void CatchRule::mode_changed(Match&, PlayMode pm) {
  if (pm != PlayMode::PlayOn) clear_passers();
}

void CatchRule::analyse(Match& m) {
  left_touched_ = right_touched_ = false;
  const PlayMode pm = m.mode();
  if (is_penalty_mode(pm) || after_goal_or_over(pm)) return;
  // A goalie that carries the ball out of its penalty area (goalie moves) commits a catch fault.
  if (const auto holder = m.ball_catcher()) {
    if (!refgeom::in_penalty_area(holder->side, m.ball().pos, m.params().ball_size))
      call_catch_fault(m, holder->side);
  }
}

}  // namespace unison::server
