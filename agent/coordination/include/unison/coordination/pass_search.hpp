#pragma once
// The pass search: F(r, pass2player(k)) (paper eq. 2) for the receiver k a ball holder chooses.

#include <optional>

#include "unison/coordination/coord_params.hpp"
#include "unison/coordination/cost_model.hpp"
#include "unison/coordination/team_view.hpp"

namespace unison::coordination {

/// The receiver chosen by a ball holder, and the pass's target.
struct PassChoice {
  Unum receiver = 0;
  Vec2 point{};                 ///< [m] where the ball is kicked to (the receiver's position)
  std::optional<double> score;  ///< the receiver's score; nullopt: the passer said it (not scored here)
};

/// F(r, pass2player(k)) for the k best_pass() chooses: controls the ball and some teammate is in
/// range with a clear lane, free of opponents, and the pass gains ground (or r is pressed). A
/// teammate other than the viewer that said last cycle it passes to k passes to k (its choice was
/// made in its own view; the others take it as evidence rather than recompute it). The viewer's
/// own pass (r is the viewer) must be a clear choice: k passes the tests with pass_silent_slack to
/// spare and its score beats every candidate passing them with the slack granted by the margin
/// (pass_silent_margin when the view is not hearing, else pass_heard_margin); the other views
/// predict r's pass as their best candidate without margin, so that a receiver that is clearly
/// best in the passer's view is also the best in its own.
std::optional<PassChoice> best_pass(const TeamView& v, const Mate& r, const CostModel& m,
                                    const CoordParams& p);

}  // namespace unison::coordination
