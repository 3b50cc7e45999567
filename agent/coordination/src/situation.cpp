#include "unison/coordination/situation.hpp"

#include <algorithm>
#include <optional>
#include <utility>
#include <vector>

namespace unison::coordination {
namespace {

/// Which side restarts in a set play (kick-offs included); Neutral for play-on and the rest.
Side kicking_side(PlayMode m) {
  for (Side s : {Side::Left, Side::Right}) {
    for (PlayMode left : {PlayMode::KickOffLeft, PlayMode::KickInLeft, PlayMode::FreeKickLeft,
                          PlayMode::CornerKickLeft, PlayMode::GoalKickLeft, PlayMode::IndFreeKickLeft})
      if (m == sided(left, s)) return s;
    // A fault of one side gives the other side the free kick (rcssserver: offside_l -> free_kick_r).
    for (PlayMode left : {PlayMode::OffsideLeft, PlayMode::BackPassLeft, PlayMode::FreeKickFaultLeft,
                          PlayMode::CatchFaultLeft, PlayMode::FoulChargeLeft, PlayMode::FoulPushLeft})
      if (m == sided(left, s)) return opposite(s);
  }
  return Side::Neutral;
}

/// [cycles] The opponents' reach: the earliest n at which an opponent running at top speed after
/// opp_start_cycles is within the kickable area (their types and bodies are unknown); nullopt when
/// none is within the horizon.
std::optional<double> opponents_reach(const TeamView& v, const CostModel& m, const CoordParams& p) {
  std::optional<double> theirs;
  const PlayerType& t0 = m.prm().types.front();
  const double kick = t0.kickable_area(m.prm().server.ball_size);
  const double top = t0.real_speed_max(m.prm().server.max_dash_power);
  Vec2 bp = v.ball.pos, bv = v.ball.vel;
  for (int n = 0; n <= p.intercept_horizon && !theirs; ++n) {
    for (const auto& o : v.opps)
      if (o.pos.dist(bp) - kick <= std::max(0.0, n - p.opp_start_cycles) * top) theirs = n;
    bp += bv;
    bv *= m.prm().server.ball_decay;
  }
  return theirs;
}

}  // namespace

bool has_ball(const TeamView& v, const Mate& r, const CostModel& m, const CoordParams& p) {
  if (!v.ball_known || r.stuck || r.frozen) return false;
  // The viewer knows exactly; a teammate's position is an estimate: a margin so that the others
  // see the holder holding the ball as it does.
  double margin = r.unum == v.viewer ? 0.0 : p.holder_margin;
  // It said last cycle that it is at the ball (cost 0) or passes: all views agree on the holder.
  // Not once the ball flies (a kicked ball is faster than a held one).
  if (r.unum != v.viewer && r.claim && r.claim->age == 0 && r.claim->handling &&
      (r.claim->pass_to || r.claim->cost <= 0.0) && v.ball.vel.length() < p.claim_hold_speed)
    margin = std::max(margin, p.claim_hold_margin);
  // Without a said claim: a teammate that handled the ball last cycle in this view (went to it or
  // held it) holds a slow ball within this view's uncertainty of it (the viewer's ball may be some
  // cycles old while the holder stops it: the receiver of its pass must see it hold the ball).
  if (r.unum != v.viewer && is_ball_handling(r.previous) && v.ball.vel.length() < p.claim_hold_speed)
    margin = std::max(margin, p.holder_margin + std::min(p.holder_sigma_max, v.ball_sigma));
  return r.state.pos.dist(v.ball.pos) <= m.type_of(r).kickable_area(m.prm().server.ball_size) + margin;
}

Phase classify_phase(const TeamView& v, const CostModel& m, const CoordParams& p) {
  if (v.mode != PlayMode::PlayOn) {
    const Side k = kicking_side(v.mode);
    if (k == v.side) return Phase::OurSetPlay;
    return Phase::OppSetPlay;
  }
  if (!v.ball_known) return Phase::Defense;
  // Our reach: the earliest P-intercept, searched in the order of the physical lower bounds.
  std::optional<double> ours;
  std::vector<std::pair<double, const Mate*>> order;
  for (const auto& r : v.mates) {
    if (r.stuck || r.frozen) continue;
    if (has_ball(v, r, m, p)) return Phase::Offense;
    order.emplace_back(m.intercept_lower_bound(r, v.ball, p.intercept_horizon) - m.params().bound_margin, &r);
  }
  std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [lb, r] : order) {
    if (ours && lb > *ours) break;
    if (const auto ic = m.intercept(*r, v.ball, p.intercept_horizon))
      ours = ours ? std::min(*ours, ic->cycles) : ic->cycles;
  }
  const std::optional<double> theirs = opponents_reach(v, m, p);
  // Nobody of ours can go: defense if they reach the ball; nobody reaches it: ours.
  if (!ours) return theirs ? Phase::Defense : Phase::Offense;
  if (!theirs) return Phase::Offense;
  return *ours <= *theirs + p.control_margin ? Phase::Offense : Phase::Defense;
}

bool our_restart(PlayMode mode, Side us) { return mode != PlayMode::PlayOn && kicking_side(mode) == us; }

}  // namespace unison::coordination
