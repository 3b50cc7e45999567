#pragma once
// The situation of a team view: who controls the ball, and the phase (offense / defense / set
// play) that selects the priority list (paper section 4).

#include "unison/coordination/coord_params.hpp"
#include "unison/coordination/cost_model.hpp"
#include "unison/coordination/team_view.hpp"

namespace unison::coordination {

/// Set plays from the play mode; in play-on, offense when a teammate controls the ball or our
/// fastest P-intercept is not later than the opponents' closed-form reach + control_margin.
Phase classify_phase(const TeamView& v, const CostModel& m, const CoordParams& p);
/// The mate controls the ball in this view (the viewer: exact kickable area; others: within the
/// kickable area of their type by their believed distance plus holder_margin, or within
/// claim_hold_margin more when it said last cycle that it is at the ball or passes, or within the
/// view's ball sigma (at most holder_sigma_max) more when it handled the ball last cycle in this
/// view and the ball is slow).
bool has_ball(const TeamView& v, const Mate& r, const CostModel& m, const CoordParams& p = {});
/// A set play restarted by our side (kick-off, kick-in, free kick, corner, goal kick, and the free
/// kick after an opponent's fault): the kick that ends it binds the kicker (RestartKick).
bool our_restart(PlayMode mode, Side us);

}  // namespace unison::coordination
