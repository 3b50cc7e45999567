#pragma once
// The feasibility function F(r, a) (paper eq. 2) as named hand-coded functions (section 4.1: "F is
// instantiated by hand-coded functions based on situation dependent features"). F(r, pass2player)
// is the pass search (pass_search.hpp).

#include <optional>

#include "unison/coordination/coord_params.hpp"
#include "unison/coordination/cost_model.hpp"
#include "unison/coordination/team_view.hpp"

namespace unison::coordination {

/// F(r, get_unstuck): only a stuck robot; F(r, a) = false for every other a when r is stuck.
bool feasible_get_unstuck(const Mate& r);
/// F(r, shoot2goal): controls the ball and the opponent goal is within shoot_dist.
bool feasible_shoot(const TeamView& v, const Mate& r, const CostModel& m, const CoordParams& p);
/// F(r, dribble): controls the ball, play-on, and no opponent close in the cone to the goal.
bool feasible_dribble(const TeamView& v, const Mate& r, const CostModel& m, const CoordParams& p);
/// F(r, clear_ball): controls the ball (always possible then: the fallback ball action).
bool feasible_clear(const TeamView& v, const Mate& r, const CostModel& m);
/// F(r, go2ball) given the higher-priority actions: the ball is known, nobody was given a
/// ball-holding action, a goalie only for balls it meets inside its penalty area, and in our goal
/// kick only the goalie (the other set plays: field players only).
bool feasible_go2ball(const TeamView& v, const Mate& r, bool ball_action_assigned, Phase phase,
                      std::optional<Vec2> meet_point);
/// F(r, goalie) = r is the goalie; F(r, offer4pass | block | mark | gohome | set_play) = not.
bool feasible_goalie(const Mate& r);
bool feasible_field_task(const Mate& r);

}  // namespace unison::coordination
