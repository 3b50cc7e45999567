// OffsideRef: offside marks at each kick, the call, the 30-cycle stoppage, the kick-off half rule.
#include <algorithm>
#include <cmath>

#include "referee_geometry.hpp"
#include "unison/model/pitch.hpp"
#include "unison/server/match.hpp"
#include "unison/server/referee.hpp"

namespace unison::server {
namespace {

/// forbid_kick_off_offside before and at a kick-off (Referee::placePlayersInTheirField): a
/// player in the opponents' half goes to x = -+player_size at a kick-off, to a random point of
/// its own half before it; the side not kicking off is pushed out of the centre circle.
void place_players_in_their_field(Match& m) {
  const bool kick_off = m.mode() == PlayMode::KickOffLeft || m.mode() == PlayMode::KickOffRight;
  const Side kicker = kick_off ? mode_side(m.mode()) : m.kick_off_side();
  for (auto& p : m.players()) {
    if (!p.enabled) continue;
    const double s = side_sign(p.id.side);  // +1: the left side, whose own half is x < 0
    const double size = m.player_types()[static_cast<std::size_t>(p.type_id)].player_size;
    if (p.pos.x * s > 0.0) {
      if (kick_off) {
        p.pos.x = -size * s;
      } else {
        // RArea(own half).randomize(): uniform over the half, drawn x first then y.
        const double x = m.rng().uniform(-Pitch::kHalfLength, 0.0) * s;
        const double y = m.rng().uniform(-Pitch::kHalfWidth, Pitch::kHalfWidth);
        p.pos = Vec2{x, y};
      }
    }
    if (p.id.side != kicker) {
      const double r = ServerParams::kKickOffClearDistance + size;
      if (p.pos.length() < r) p.pos = refgeom::circle_edge(Vec2{}, r, p.pos);
    }
  }
}

}  // namespace

void OffsideRule::kick_failed(Match& m, const PlayerState& kicker) {
  // checkIntentionalAction: a candidate trying to play a ball within the active area is offside.
  if (!m.params().use_offside) return;
  const double r = m.params().offside_active_area_size;
  for (const Candidate& c : candidates_) {
    const PlayerState* p = m.player(c.id);
    if (c.id == kicker.id && p && p->pos.dist2(m.ball().pos) < r * r) {
      offside_pos_ = c.pos;
      call_offside(m);
      return;
    }
  }
}

void OffsideRule::set_mark(Match& m, const PlayerState& kicker, double accel_r) {
  if (!m.params().use_offside) return;
  const Cycle t = m.event_time();
  const int st = m.event_stoppage();
  if (t == last_kick_time_ && st == last_kick_stoppage_) {
    // Two players played the ball in the same cycle: nobody's pass, no offside.
    last_kicker_side_ = Side::Neutral;
    candidates_.clear();
    return;
  }
  if (t != last_kick_time_) last_kick_accel_ = 0.0;
  last_kick_time_ = t;
  last_kick_stoppage_ = st;
  // The side of the strongest kick of the cycle is the passing side (a touch has accel 0 and
  // keeps the previous passer's side).
  if (last_kick_accel_ < accel_r) {
    last_kicker_side_ = kicker.id.side;
    last_kick_accel_ = accel_r;
  }
  for (const Candidate& c : candidates_) {
    if (c.id == kicker.id) {
      offside_pos_ = c.pos;
      call_offside(m);
      return;
    }
  }
  candidates_.clear();
  switch (m.mode()) {
    // No offside from a goal kick, a kick-in or a corner kick.
    case PlayMode::GoalKickLeft:
    case PlayMode::GoalKickRight:
    case PlayMode::KickInLeft:
    case PlayMode::KickInRight:
    case PlayMode::CornerKickLeft:
    case PlayMode::CornerKickRight: return;
    default: break;
  }
  const Side side = kicker.id.side;
  if (side == Side::Neutral) return;
  // Work in the kicker's attacking direction: depth = x * s grows towards the opponents' goal.
  const double s = side_sign(side);
  // The two deepest opponents, counting from the half-way line (depth 0).
  double first = 0.0, second = 0.0;
  for (const auto& p : m.players()) {
    if (!p.enabled || p.id.side == side) continue;
    const double d = p.pos.x * s;
    if (d > second) {
      second = d;
      if (second > first) std::swap(first, second);
    }
  }
  const double line = std::max(second, m.ball().pos.x * s);
  for (const auto& p : m.players()) {
    if (!p.enabled || p.id.side != side || p.id.unum == kicker.id.unum) continue;
    if (p.pos.x * s > line) candidates_.push_back(Candidate{p.id, Vec2{line * s, p.pos.y}});
  }
}

void OffsideRule::call_offside(Match& m) {
  if (is_penalty_mode(m.mode()) || last_kicker_side_ == Side::Neutral) return;
  const double margin = m.params().ckick_margin;
  const Rect pt{{-Pitch::kHalfLength + margin, -Pitch::kHalfWidth + margin},
                {Pitch::kHalfLength - margin, Pitch::kHalfWidth - margin}};
  const Rect g_l = Pitch::goal_area(Side::Left);
  const Rect g_r = Pitch::goal_area(Side::Right);
  const Vec2 o = offside_pos_;
  Vec2 pos = o;
  const double gy = (o.y > 0 ? 1.0 : -1.0) * Pitch::kGoalAreaHalfWidth;
  // From beyond the goal line or inside a goal area the free kick is taken at the goal area's
  // corner; elsewhere it is kept inside the corner-kick margins.
  if (o.x > Pitch::kHalfLength || g_r.contains(o))
    pos = Vec2{Pitch::kHalfLength - Pitch::kGoalAreaLength, gy};
  else if (o.x < -Pitch::kHalfLength || g_l.contains(o))
    pos = Vec2{-Pitch::kHalfLength + Pitch::kGoalAreaLength, gy};
  else if (!pt.contains(o))
    pos = pt.clamp(o);
  const Side offender = last_kicker_side_;
  candidates_.clear();
  m.place_ball(pos);  // also releases a held ball
  m.change_mode(sided(PlayMode::OffsideLeft, offender));
  m.place_players_in_field();
  after_offside_ = 0;
}

void OffsideRule::keep_players_back(Match& m) {
  // checkPlayerAfterOffside: the offending side stays 2.5 m off the ball and on its side of the
  // offside line, offside_kick_margin behind it.
  const Side offender = mode_side(m.mode());
  const double s = side_sign(offender);
  const double kRadius = 2.5;  // rcssserver uses 2.5 here, not offside_active_area_size
  const double limit = offside_pos_.x * s - m.params().offside_kick_margin;  // depth
  for (auto& p : m.players()) {
    if (!p.enabled || p.id.side != offender) continue;
    if (p.pos.dist(offside_pos_) < kRadius) p.pos = refgeom::circle_edge(offside_pos_, kRadius, p.pos);
    // Beyond the offside line (in the kicker's attacking direction): to the line minus the margin.
    if (p.pos.x * s > offside_pos_.x * s) p.pos.x = limit * s;
  }
}

void OffsideRule::analyse(Match& m) {
  const auto& sp = m.params();
  if (!sp.use_offside) return;
  const PlayMode pm = m.mode();
  if (is_penalty_mode(pm)) return;
  if (pm == PlayMode::BeforeKickOff || pm == PlayMode::KickOffLeft || pm == PlayMode::KickOffRight) {
    if (sp.forbid_kick_off_offside) place_players_in_their_field(m);
    return;
  }
  if (pm == PlayMode::OffsideLeft || pm == PlayMode::OffsideRight) {
    const Side offender = mode_side(pm);
    ++after_offside_;
    if (after_offside_ > StoppageTiming::kWait - StoppageTiming::kClearTime)
      m.clear_players_from_ball(offender, ServerParams::kKickOffClearDistance);
    keep_players_back(m);
    if (after_offside_ > StoppageTiming::kWait)
      m.change_mode(sided(PlayMode::FreeKickLeft, opposite(offender)));
    return;
  }
  if (pm != PlayMode::PlayOn) candidates_.clear();
}

}  // namespace unison::server
