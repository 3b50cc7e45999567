#pragma once
// The parameters of the soccer instantiation: feasibility, the pass search, the priority lists'
// target points, the cost c(r, a) (eq. 5) and the claim rules of the coordinator. Alternatives
// that were measured, with their figures: docs/coordination-notes.md.

#include "unison/coordination/team_view.hpp"

namespace unison::coordination {

enum class Method { Greedy, Optimal };

struct CoordParams {
  ViewParams view{};
  double shoot_dist = 22.0;         ///< [m] shoot2goal feasible when the goal centre is closer
  double pass_min = 5.0;            ///< [m]
  double pass_max = 32.0;           ///< [m]
  double lane_width = 1.6;          ///< [m] an opponent closer to the pass line blocks it ...
  double lane_growth = 0.09;        ///< [m/m] ... plus this per metre along the line
  double lane_beyond = 1.0;         ///< [m] ... up to this far past the receiver
  double receiver_free = 2.5;       ///< [m] a receiver with an opponent this close is not a target
  double pass_gain = 4.0;           ///< [m] a pass must advance the ball this much (own-frame x) ...
  double pressure_dist = 4.0;       ///< [m] ... unless an opponent is this close to the holder
  double pass_back_max = 12.0;      ///< [m] under pressure, a pass may go back at most this far
  double receiver_max_sigma = 4.0;  ///< [m] only teammates believed this well are pass targets
  double pass_dist_weight = 0.1;    ///< [score/m] a receiver's score loses this per metre of pass
                                    ///  (a shorter pass is safer)
  double pass_free_weight = 0.3;    ///< [score/m] ... and gains this per metre of its free space ...
  double pass_free_cap = 8.0;       ///< [m] ... up to this much (farther opponents do not matter)
  double pass_keep_bonus = 3.0;     ///< [score] for last cycle's receiver (its receive_pass stays valid)
  double pass_said_bonus = 8.0;     ///< [score] for the receiver the passer said (it waits for the pass)
  /// A silent pass is played only when the passer's choice is robust to the difference of two
  /// views (best_pass); off by default (docs/coordination-notes.md: silent passes).
  double pass_silent_margin = 0.0;    ///< [score ~ m of own-frame x] over the runner-up when silent
  double pass_heard_margin = 0.0;     ///< [score] the same when the receiver hears the said receiver
  double pass_silent_slack = 0.0;     ///< [m] on the receiver's free space, the lane width and the
                                      ///  pass gain / distance limits
  double dribble_space = 5.0;         ///< [m] dribble feasible when no opponent this close ahead ...
  double dribble_cone = 60.0;         ///< [deg] ... inside this half-angle towards the goal
  double dribble_step = 8.0;          ///< [m] the dribble target: this far ahead ...
  double dribble_inside = 2.0;        ///< [m] ... and at least this far inside the field lines
  int intercept_horizon = 60;         ///< [cycles] go2ball search horizon
  double opp_start_cycles = 1.0;      ///< [cycles] an opponent is believed to start this late before it
                                      ///  runs at top speed (classify_phase: their bodies are unknown)
  double offer_ahead = 10.0;          ///< [m] offer4pass points: ahead of the ball ...
  double offer_side = 12.0;           ///< [m] ... and to each side
  double offer_offside_margin = 1.0;  ///< [m] offer points stay this far behind the offside line
  double offer_inside = 4.0;          ///< [m] offer points stay this far inside the field lines ...
  double offer_mirror_share = 0.8;    ///< ... else lie this share of offer_side to the ball's other side
  int offer_count = 2;                ///< offer4pass slots in offense
  int mark_count = 3;                 ///< mark slots in defense
  double mark_dist = 1.5;             ///< [m] marking point: goal-side of the opponent
  double mark_zone_x = 10.0;          ///< [m, own frame] only opponents short of this x are marked
  double block_dist = 3.5;            ///< [m] block point: goal-side of the ball ...
  int block_lead_cycles = 2;          ///< [cycles] ... where the ball is this much later ...
  double block_inside = 1.0;          ///< [m] ... and at least this far inside the field lines
  double setplay_clear_margin = 0.5;  ///< [m] in their set play, homes keep the 9.15 m circle
                                      ///  (ServerParams::kCenterCircleR) plus this from the ball ...
  double setplay_home_outside = 3.0;  ///< [m] ... and may lie this far outside the field lines
  double detour_radius = 2.0;         ///< [m] eq. 8: paths keep this far from assigned targets
  double stability_bonus = 2.0;       ///< [cycles] subtracted from c(r, a) when r keeps its task a
  double home_stability_bonus = 0.5;  ///< [cycles] the same for offer/mark/block/gohome
  double go2ball_tie_cycles = 0.5;    ///< [cycles] go2ball costs within this + go2ball_tie_share x the
                                      ///  least are near ties: last cycle's handler goes, else the
                                      ///  lower number (greedy only; both 0: the plain argmin)
  double go2ball_tie_share = 0.1;     ///< see go2ball_tie_cycles
  int control_margin = 1;             ///< [cycles] we control the ball when our reach <= theirs + this
  int setplay_wait = 15;              ///< [cycles] our set-play kicker waits this long before kicking
  double holder_margin = 0.4;         ///< [m] has_ball() margin for teammates other than the viewer
                                      ///  (their say is on a 0.2 m grid and a cycle old)
  double claim_hold_margin = 1.0;     ///< [m] a teammate that said it is at the ball / passes holds it
                                      ///  in every view while the ball is this close beyond its kickable area
  double claim_hold_speed = 0.8;      ///< [m/cycle] ... and slower than this (a held ball, not a kicked one)
  double pass_played_cone =
      25.0;  ///< [deg] a pass played to the viewer heads for it within this (pass_played)
  double holder_sigma_max = 1.0;      ///< [m] a teammate that handled the ball last cycle holds a slow
                                      ///  ball within its kickable area + the view's ball sigma, at
                                      ///  most this much (has_ball)
  double claim_take_margin = 3.0;     ///< [cycles] a newcomer takes the ball from a teammate that said it
                                      ///  handles it only when it is faster by more than this
  int restart_max_cycles = 100;       ///< [cycles] our restart kicker is free again after this at the latest
  double touch_dist = 1.0;            ///< [m] a player seen this close to the ball touched it (lifts the
                                      ///  restart kicker's bar)
  int takeover_belief = 1;            ///< [cycles] the own view's handler that said no claim is taken over
                                      ///  only after it was believed to handle the ball this long (waiting
                                      ///  longer leaves the ball to nobody more often)
  bool takeover_skips_yields = true;  ///< a cycle in which the own view's handler said no claim while
                                      ///  another's stood does not count towards takeover_belief
  int silent_yield_max = 2;           ///< [cycles] a newcomer yields to a teammate that goes in the
                                      ///  simulation without having said so at most this long (then
                                      ///  that teammate's claim must have been heard if it goes)
  bool claim_after_kick = true;       ///< a shot's or clearance's kicker says whether it chases the ball
                                      ///  it sent (claim_after_kick in coordinator.hpp)
  bool restart_handoff = true;        ///< our restart kicker says the kick that leaves it (the set play's
                                      ///  kick, or the second of a compound one) as a pass to the
                                      ///  teammate its view sends to the ball (handoff_after_kick)
  bool open_play_handoff = true;      ///< in play_on, a shot or clearance that its kicker does not chase
                                      ///  (claim_after_kick) and a tackle (the tackler is frozen) are said
                                      ///  so too, as a handoff (TeamSay::handoff) that its receiver takes
                                      ///  wherever the ball heads
  bool release_handoff = true;        ///< the incumbent that may no longer play the ball it claimed (a
                                      ///  goalie outside its area), or is stuck, hands it to its view's
                                      ///  handler (TeamDecision::release_to)
  Method method = Method::Greedy;
};

}  // namespace unison::coordination
