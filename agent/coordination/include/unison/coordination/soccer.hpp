#pragma once
// The paper's cooperative action selection instantiated for soccer (sections 2, 3.2 and 4):
//  * classify_phase(): offense / defense / set play, which selects the priority list;
//  * priority_list(): the actions in priority order (eq. 4), one slot per action instance;
//  * the feasibility function F(r, a) (eq. 2) as named hand-coded functions (section 4.1: "F is
//    instantiated by hand-coded functions based on situation dependent features");
//  * the cost c(r, a) (eq. 5): infinite when infeasible, else the neural projector's predicted
//    cycles P(r, a) for r to reach the action's target state, through an intermediate state
//    around already-assigned teammates' targets (eq. 8), minus a small stability bonus when r
//    keeps the task it executed last cycle;
//  * assign_team(): the greedy algorithm (eq. 3) or, as an option, the optimal assignment (eq. 1).
// Everything is a pure function of (TeamView, CostModel, FormationSet, CoordParams).

#include <optional>
#include <span>
#include <vector>

#include "unison/coordination/assignment.hpp"
#include "unison/coordination/team_view.hpp"
#include "unison/formation/formation.hpp"
#include "unison/predictor/projector.hpp"
#include "unison/sim/world.hpp"

namespace unison::coordination {

enum class Method { Greedy, Optimal };

struct CoordParams {
  ViewParams view{};
  double shoot_dist = 22.0;         ///< [m] shoot2goal feasible when the goal centre is closer
  double pass_min = 5.0;            ///< [m]
  double pass_max = 32.0;           ///< [m]
  double lane_width = 1.6;          ///< [m] an opponent closer to the pass line blocks it ...
  double lane_growth = 0.09;        ///< [m/m] ... plus this per metre along the line
  double receiver_free = 2.5;       ///< [m] a receiver with an opponent this close is not a target
  double pass_gain = 4.0;           ///< [m] a pass must advance the ball this much (own-frame x) ...
  double pressure_dist = 4.0;       ///< [m] ... unless an opponent is this close to the holder
  double pass_back_max = 12.0;      ///< [m] under pressure, a pass may go back at most this far
  double receiver_max_sigma = 4.0;  ///< [m] only teammates believed this well are pass targets
  // A silent pass (the receiver cannot hear who is meant: communication off or broken down,
  // TeamView::hearing false) is matched only when the receiver's own view, built from other
  // sightings, picks the same receiver. The passer therefore plays it only when its choice is
  // robust to the difference of two views: its receiver passes every test with this slack to
  // spare, and beats every teammate that passes them with this slack against it by the margin.
  // Off by default: measured over 3 games --comm=off (seeds 1-3), margin 2.5 / slack 0.8 gave the
  // same pass-match (68%, 15/22 and 14/21) as none (68%, 23/34) with a third fewer passes: the
  // silent mismatches come mostly from the holder itself (which view believes it holds the ball,
  // shoots or is pressed), not from near-tied receivers.
  double pass_silent_margin = 0.0;    ///< [score ~ m of own-frame x] over the runner-up when silent
                                      ///  (2.5 was tried)
  double pass_heard_margin = 0.0;     ///< [score] the same when the receiver hears the said receiver
  double pass_silent_slack = 0.0;     ///< [m] on the receiver's free space, the lane width and the
                                      ///  pass gain / distance limits (0.8 was tried: the views'
                                      ///  position error of a teammate seen recently)
  double dribble_space = 5.0;         ///< [m] dribble feasible when no opponent this close ahead ...
  double dribble_cone = 60.0;         ///< [deg] ... inside this half-angle towards the goal
  double dribble_step = 8.0;          ///< [m] the dribble target: this far ahead
  int intercept_horizon = 60;         ///< [cycles] go2ball search horizon
  double offer_ahead = 10.0;          ///< [m] offer4pass points: ahead of the ball ...
  double offer_side = 12.0;           ///< [m] ... and to each side
  int offer_count = 2;                ///< offer4pass slots in offense
  int mark_count = 3;                 ///< mark slots in defense
  double mark_dist = 1.5;             ///< [m] marking point: goal-side of the opponent
  double block_dist = 3.5;            ///< [m] block point: goal-side of the ball
  double detour_radius = 2.0;         ///< [m] eq. 8: paths keep this far from assigned targets
  double stability_bonus = 2.0;       ///< [cycles] subtracted from c(r, a) when r keeps its task a
                                      ///  (also giving it to a dribbler, clearer or shooter that
                                      ///  chases its own ball was measured over 16 games, seeds
                                      ///  1-16: exactly one on the ball 98.03 -> 97.87%; views that
                                      ///  took a pass for a dribble gave the passer the bonus, and
                                      ///  nobody went after a pass in 136 cycles instead of 65)
  double home_stability_bonus = 0.5;  ///< [cycles] the same for offer/mark/block/gohome
  double go2ball_tie_cycles = 0.5;    ///< [cycles] go2ball costs within this + go2ball_tie_share x the
                                      ///  least are near ties: last cycle's handler goes, else the
                                      ///  lower number (greedy only; both 0: the plain argmin; a wider
                                      ///  window, 1.0 + 0.2, was measured over 16 games: exactly one
                                      ///  on the ball 97.13% against 97.36% on the same seeds)
  double go2ball_tie_share = 0.1;     ///< see go2ball_tie_cycles
  int control_margin = 1;             ///< [cycles] we control the ball when our reach <= theirs + this
  int setplay_wait = 15;              ///< [cycles] our set-play kicker waits this long before kicking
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
                                      ///  only after it was believed to handle the ball this long (2 was
                                      ///  measured over 16 games, seeds 1-16: more than one on the ball
                                      ///  1.31 -> 1.19 %, none 1.31 -> 1.54 %, exactly one 97.36 ->
                                      ///  97.27 %; so was a taker that says its claim and goes only
                                      ///  next cycle: 1.01 % / 1.71 % / 97.29 %. Of 279 takeovers in 6
                                      ///  games 179 ran beside another player (the silent handler had
                                      ///  started just then), but waiting leaves the ball to nobody
                                      ///  more often than that)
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
                                      ///  wherever the ball heads (48 games, seeds 1-48: exactly one on the
                                      ///  ball 97.90 -> 98.21%, paired +0.31 +- 0.15; seeds 1-16: the gaps
                                      ///  after a tackle 118 -> 27 cycles)
  bool release_handoff = true;        ///< the incumbent that may no longer play the ball it claimed (a
                                      ///  goalie outside its area), or is stuck, hands it to its view's
                                      ///  handler (TeamDecision::release_to; with hearing_window 12,
                                      ///  16 games, seeds 1-16 / 17-32: exactly one on the ball
                                      ///  98.39 -> 98.73 / 98.49 -> 98.74%)
  Method method = Method::Greedy;
};

/// One instance of an action in the priority list.
struct Slot {
  Task task = Task::NoOperation;
  int index = 0;                                   ///< which offer point / marked opponent
  std::optional<predictor::TargetState> target{};  ///< fixed target state (offer/block/mark)
};

/// One robot's part of an assignment.
struct Entry {
  Unum unum = 0;
  Task task = Task::NoOperation;
  std::optional<Unum> partner{};  ///< pass2player: receiver; receive_pass: passer
  std::optional<double> cost{};   ///< [cycles] c(r, a) used by the assignment
  std::optional<predictor::TargetState> target{};
};

struct TeamAssignment {
  Phase phase = Phase::Offense;
  std::vector<Entry> entries;  ///< one per teammate of the view, in the view's order
  double total = 0.0;          ///< [cycles] sum of the assigned costs
  [[nodiscard]] const Entry* of(Unum u) const;
  /// The teammate executing a ball-handling task, if exactly one does.
  [[nodiscard]] std::vector<Unum> ball_handlers() const;
};

/// P(r, a): the projector on teammates' motion states, with the player types, and the P-based
/// intercept search for go2ball. Results of the intercept search are cached per (state, ball)
/// until clear_cache(), because the mental simulation asks the same question in many views.
class CostModel {
 public:
  CostModel(const predictor::Projector& projector, sim::SimParams prm)
      : projector_(projector), prm_(std::move(prm)) {}
  [[nodiscard]] const sim::SimParams& prm() const { return prm_; }
  [[nodiscard]] const PlayerType& type_of(const Mate& m) const;
  /// [cycles] P from the mate's state to t.
  [[nodiscard]] double cycles(const Mate& m, const predictor::TargetState& t) const;
  /// Eq. 8: when the straight path to t passes closer than `radius` to one of `obstacles` (other
  /// than t itself), the time through the intermediate state beside the nearest such obstacle.
  [[nodiscard]] double cycles_avoiding(const Mate& m, const predictor::TargetState& t,
                                       std::span<const Vec2> obstacles, double radius) const;
  struct Intercept {
    double cycles = 0.0;  ///< [cycles] when the mate can be at the ball
    Vec2 point{};         ///< [m] where
  };
  /// The earliest n (<= horizon) at which P(mate -> ball position after n cycles) <= n.
  [[nodiscard]] std::optional<Intercept> intercept(const Mate& m, const BallState& ball, int horizon) const;
  void clear_cache() const { cache_.clear(); }
  [[nodiscard]] long projector_calls() const { return calls_; }

 private:
  struct CacheEntry {
    predictor::MotionState s;
    int type;
    BallState ball;
    std::optional<Intercept> result;
  };
  const predictor::Projector& projector_;
  sim::SimParams prm_;
  mutable std::vector<CacheEntry> cache_;
  mutable long calls_ = 0;
};

/// The receiver chosen by a ball holder, and the pass's target.
struct PassChoice {
  Unum receiver = 0;
  Vec2 point{};  ///< [m] where the ball is kicked to (the receiver's position)
  double score = 0.0;
};

/// [cycles] Physical lower bounds used to skip projector calls (branch and bound): the earliest
/// cycle a mate could meet the ball moving at most player_speed_max per cycle, and the cycles to
/// walk to a target. The assignment allows P 1.5 cycles below them.
double intercept_lower_bound(const Mate& r, const BallState& ball, const PlayerType& type, double decay,
                             int horizon);
double move_lower_bound(const Mate& r, const Vec2& target, const PlayerType& type);

// ---------------------------------------------------------------- situation and feasibility (eq. 2)
/// Set plays from the play mode; in play-on, offense when a teammate controls the ball or our
/// fastest P-intercept is not later than the opponents' closed-form reach + control_margin.
Phase classify_phase(const TeamView& v, const CostModel& m, const CoordParams& p);
/// The mate controls the ball in this view (the viewer: exact kickable area; others: within the
/// kickable area of their type by their believed distance, or within claim_hold_margin more when
/// it said last cycle that it is at the ball or passes, or within the view's ball sigma (at most
/// holder_sigma_max) more when it handled the ball last cycle in this view and the ball is slow).
bool has_ball(const TeamView& v, const Mate& r, const CostModel& m, const CoordParams& p = {});
/// A set play restarted by our side (kick-off, kick-in, free kick, corner, goal kick, and the free
/// kick after an opponent's fault): the kick that ends it binds the kicker (RestartKick).
bool our_restart(PlayMode mode, Side us);
/// F(r, get_unstuck): only a stuck robot; F(r, a) = false for every other a when r is stuck.
bool feasible_get_unstuck(const Mate& r);
/// F(r, shoot2goal): controls the ball and the opponent goal is within shoot_dist.
bool feasible_shoot(const TeamView& v, const Mate& r, const CostModel& m, const CoordParams& p);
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

// ---------------------------------------------------------------- priorities (eq. 4) and targets
/// Offense: get_unstuck (one per stuck mate), shoot2goal, pass2player, dribble, clear_ball,
///   go2ball, receive_pass, offer4pass x offer_count, gohome x N, goalie.
/// Defense: get_unstuck..., go2ball, block, mark x mark_count, gohome x N, goalie.
/// Our set play: get_unstuck..., go2ball (the kicker), offer4pass x offer_count, gohome x N, goalie;
///   once the kicker holds the ball and waited setplay_wait cycles, the offense list.
/// Opponent set play: get_unstuck..., set_play x N, goalie.
std::vector<Slot> priority_list(const TeamView& v, Phase phase, const CostModel& m, const CoordParams& p);
/// The formation home of a mate for the phase (global).
Vec2 home_of(const TeamView& v, const Mate& r, Phase phase, const FormationSet& f);

// ---------------------------------------------------------------- the assignment (eq. 1, 3, 5)
TeamAssignment assign_team(const TeamView& v, const CostModel& m, const FormationSet& f,
                           const CoordParams& p);
/// The same with one mate's ball-handling made infeasible (used to resolve a conflict found by
/// the mental simulation: that mate yields the ball to a teammate with a better claim).
TeamAssignment assign_team_excluding_ball(const TeamView& v, const CostModel& m, const FormationSet& f,
                                          const CoordParams& p, Unum excluded);
/// The same with ball handling feasible for `only` alone (the claimant keeping the ball).
TeamAssignment assign_team_ball_to(const TeamView& v, const CostModel& m, const FormationSet& f,
                                   const CoordParams& p, Unum only);

}  // namespace unison::coordination
