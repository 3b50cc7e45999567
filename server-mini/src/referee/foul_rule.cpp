// FoulRef: the v14 tackle fouls (charge, yellow and red cards) and the 30-cycle stoppage after
// them. The judgement follows rcssserver's Referee::checkFoul, the call FoulRef::callFoul.
#include <algorithm>
#include <cmath>

#include "referee_geometry.hpp"
#include "unison/model/pitch.hpp"
#include "unison/server/match.hpp"
#include "unison/server/referee.hpp"
#include "unison/sim/physics.hpp"

namespace unison::server {
namespace {

bool is_foul_mode(PlayMode pm) {
  return pm == PlayMode::FoulChargeLeft || pm == PlayMode::FoulChargeRight || pm == PlayMode::FoulPushLeft ||
         pm == PlayMode::FoulPushRight;
}

const PlayerType& type_of(const Match& m, const PlayerState& p) {
  const auto& types = m.player_types();
  const int last = static_cast<int>(types.size()) - 1;
  return types[static_cast<std::size_t>(std::clamp(p.type_id, 0, last))];
}

}  // namespace

TackleFoul judge_tackle_foul(Match& m, const PlayerState& tackler, bool foul) {
  TackleFoul v;
  const ServerParams& sp = m.params();
  const double detect_p = type_of(m, tackler).foul_detect_probability;
  const Vec2 to_ball = m.ball().pos - tackler.pos;
  const double ball_dist2 = to_ball.dot(to_ball);
  const Angle ball_angle = to_ball.dir();
  const double tackler_size = type_of(m, tackler).player_size;
  for (PlayerState& o : m.players()) {
    if (!o.enabled || o.id.side == tackler.id.side) continue;
    if (!sim::ball_kickable(o, m.ball(), type_of(m, o), sp)) continue;
    bool seen = false;
    if (foul) {
      // Player::setFoulCharged: frozen whether or not the referee sees it.
      o.foul_cycles = sp.foul_cycles;
      o.command_done = true;
      if (m.rng().bernoulli(detect_p)) {
        seen = true;
        v.charge = true;
      }
    }
    if (!m.dashed(o.id)) continue;
    const Vec2 rel = o.pos - tackler.pos;
    if (rel.dot(rel) > ball_dist2) continue;  // farther than the ball
    // In the tackler->ball frame: ahead of the tackler and across the line by at most both sizes.
    const double along = rel.dot(Vec2::polar(1.0, ball_angle));
    const double across = rel.dot(Vec2::polar(1.0, ball_angle + Angle::deg(90.0)));
    if (along < 0.0 || std::fabs(across) > type_of(m, o).player_size + tackler_size) continue;
    // Facing away from the tackler (charged from behind).
    if ((o.body - ball_angle).abs_deg() > 90.0) continue;
    if (foul) {
      if (seen) {
        v.yellow = true;
        if (m.rng().bernoulli(sp.red_card_probability)) {
          v.yellow = false;
          v.red = true;
        }
      }
    } else if (m.rng().bernoulli(detect_p)) {
      v.charge = true;
      // rcssserver's draw: an unintentional foul seen from behind is a yellow card with
      // red_card_probability.
      if (m.rng().bernoulli(sp.red_card_probability)) v.yellow = true;
    }
  }
  return v;
}

void FoulRule::tackle_taken(Match& m, const PlayerState& tackler, double, bool foul) {
  if (is_penalty_mode(m.mode())) return;  // PenaltyRule's
  const TackleFoul v = judge_tackle_foul(m, tackler, foul);
  if (!v.any()) return;
  call_foul(m, tackler);
  if (v.red)
    m.red_card(tackler.id);
  else if (v.yellow)
    m.yellow_card(tackler.id);
}

void FoulRule::call_foul(Match& m, const PlayerState& tackler) {
  const Side side = tackler.id.side;
  Vec2 pos = refgeom::truncate_to_pitch(tackler.pos);
  pos = refgeom::move_out_of_goal_area(Side::Neutral, pos);
  // The free kick is the fouled side's: never inside its own penalty area.
  pos = refgeom::move_out_of_penalty(opposite(side), pos);
  m.place_ball(pos);  // also releases a held ball
  m.change_mode(sided(PlayMode::FoulChargeLeft, side));
  m.count_foul(tackler.id);
  after_foul_ = 0;
}

void FoulRule::mode_changed(Match&, PlayMode pm) {
  if (is_foul_mode(pm)) after_foul_ = 0;
}

void FoulRule::analyse(Match& m) {
  const PlayMode pm = m.mode();
  if (is_penalty_mode(pm) || !is_foul_mode(pm)) return;
  const Side offender = mode_side(pm);
  const bool in_area = refgeom::in_penalty_area(offender, m.ball().pos, m.params().ball_size);
  ++after_foul_;
  if (after_foul_ > kAfterFoulWait - StoppageTiming::kClearTime) {
    // Referee::clearPlayersFromBall: the goal-area distance in the offender's penalty area, and
    // defenders may stand on their goal line (an indirect clearance).
    m.clear_players_from_ball(offender,
                              in_area ? Pitch::kGoalAreaLength : ServerParams::kKickOffClearDistance, true);
  }
  if (after_foul_ > kAfterFoulWait)
    m.change_mode(sided(in_area ? PlayMode::IndFreeKickLeft : PlayMode::FreeKickLeft, opposite(offender)));
}

}  // namespace unison::server
