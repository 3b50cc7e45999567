#include "unison/coordination/feasibility.hpp"

#include <cmath>

#include "unison/coordination/pitch_rules.hpp"
#include "unison/coordination/situation.hpp"
#include "view_frame.hpp"

namespace unison::coordination {

bool feasible_get_unstuck(const Mate& r) { return r.stuck; }

bool feasible_shoot(const TeamView& v, const Mate& r, const CostModel& m, const CoordParams& p) {
  return has_ball(v, r, m, p) && r.state.pos.dist(opp_goal(v)) < p.shoot_dist;
}

bool feasible_dribble(const TeamView& v, const Mate& r, const CostModel& m, const CoordParams& p) {
  if (!has_ball(v, r, m, p)) return false;
  const Angle forward = (opp_goal(v) - r.state.pos).dir();
  for (const auto& o : v.opps) {
    if (o.pos.dist(r.state.pos) < p.dribble_space &&
        std::fabs(((o.pos - r.state.pos).dir() - forward).deg()) < p.dribble_cone)
      return false;
  }
  return true;
}

bool feasible_clear(const TeamView& v, const Mate& r, const CostModel& m) { return has_ball(v, r, m); }

bool feasible_go2ball(const TeamView& v, const Mate& r, bool ball_action_assigned, Phase phase,
                      std::optional<Vec2> meet_point) {
  if (r.stuck || !v.ball_known || ball_action_assigned) return false;
  if (phase == Phase::OppSetPlay) return false;
  if (phase == Phase::OurSetPlay) return goalie_restart(v.mode, v.side, v.ball.pos) ? r.goalie : !r.goalie;
  if (r.goalie) return meet_point && Pitch::penalty_area(v.side).contains(*meet_point);
  return true;
}

bool feasible_goalie(const Mate& r) { return r.goalie && !r.stuck; }
bool feasible_field_task(const Mate& r) { return !r.goalie && !r.stuck; }

}  // namespace unison::coordination
