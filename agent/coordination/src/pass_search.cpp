#include "unison/coordination/pass_search.hpp"

#include <algorithm>

#include "unison/coordination/pitch_rules.hpp"
#include "unison/coordination/situation.hpp"
#include "view_frame.hpp"

namespace unison::coordination {

std::optional<PassChoice> best_pass(const TeamView& v, const Mate& r, const CostModel& m,
                                    const CoordParams& p) {
  if (!has_ball(v, r, m, p)) return std::nullopt;
  const Vec2 ball = v.ball.pos;
  if (r.unum != v.viewer && r.claim && r.claim->pass_to && r.claim->age == 0) {
    if (const Mate* k = v.mate(*r.claim->pass_to); k && k->unum != r.unum && !k->stuck)
      return PassChoice{k->unum, k->state.pos, std::nullopt};
  }
  const double holder_x = to_own(v, r.state.pos).x;
  const std::optional<double> holder_free = nearest_opp_dist(v, r.state.pos);
  const bool pressed = holder_free && *holder_free < p.pressure_dist;
  // The score of k as a receiver when it passes every test with `slack` [m] to spare (a negative
  // slack relaxes them), else nothing.
  const auto score_of = [&](const Mate& k, double slack) -> std::optional<double> {
    if (k.unum == r.unum || k.stuck || k.goalie || !k.known || k.sigma > p.receiver_max_sigma) return {};
    const double dist = k.state.pos.dist(ball);
    if (dist < p.pass_min + slack || dist > p.pass_max - slack) return {};
    const double kx = to_own(v, k.state.pos).x;
    if (!(kx >= holder_x + p.pass_gain + slack || (pressed && kx >= holder_x - p.pass_back_max + slack)))
      return {};
    // Without opponents all of pass_free_cap counts as free space.
    const std::optional<double> free = nearest_opp_dist(v, k.state.pos);
    if (free && *free < p.receiver_free + slack) return {};
    const PassLane lane(ball, k.state.pos, LaneShape{p.lane_width + slack, p.lane_growth, p.lane_beyond});
    if (std::any_of(v.opps.begin(), v.opps.end(), [&](const Opponent& o) { return lane.blocked_by(o.pos); }))
      return {};
    double score = kx - p.pass_dist_weight * dist +
                   p.pass_free_weight * std::min(p.pass_free_cap, free.value_or(p.pass_free_cap));
    // Keep the receiver chosen last cycle (so that the receiver's receive_pass stays valid).
    if (r.previous == Task::Pass2Player && r.previous_partner == k.unum) score += p.pass_keep_bonus;
    // ... and the one it said (the receiver heard it and waits for this pass).
    if (r.claim && r.claim->pass_to == k.unum) score += p.pass_said_bonus;
    return score;
  };
  std::optional<PassChoice> best;
  if (r.unum != v.viewer) {
    // A teammate's pass as this view predicts it: its best candidate.
    for (const auto& k : v.mates)
      if (const auto sc = score_of(k, 0.0); sc && (!best || *sc > *best->score))
        best = PassChoice{k.unum, k.state.pos, *sc};  // ties: lower unum
    return best;
  }
  // The viewer's own pass: a clear choice (see pass_silent_margin).
  const double slack = v.hearing ? 0.0 : p.pass_silent_slack;
  const double margin = v.hearing ? p.pass_heard_margin : p.pass_silent_margin;
  for (const auto& k : v.mates)
    if (const auto sc = score_of(k, slack); sc && (!best || *sc > *best->score))
      best = PassChoice{k.unum, k.state.pos, *sc};
  if (!best || margin <= 0.0) return best;
  for (const auto& k : v.mates) {
    if (k.unum == best->receiver) continue;
    if (const auto sc = score_of(k, -slack); sc && *sc > *best->score - margin) return std::nullopt;
  }
  return best;
}

}  // namespace unison::coordination
