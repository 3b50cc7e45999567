#pragma once
// The per-agent coordinator: mental simulation of every teammate (paper section 2, fig. 1).
// Each cycle the agent
//   1. updates its stuck belief with Δ and the dead teammates (monitor.hpp),
//   2. builds its own team view and, for every alive teammate j, j's view (its own estimate plus
//      the key features j said last, their uncertainty growing with age; its own estimate alone
//      when communication fails or is off),
//   3. runs the same assignment j runs (assign_team on j's view) and reads j's part, and
//   4. acts on its own part of the assignment of its own view. When the simulation shows that a
//      teammate handles the ball in its own view while this agent would go to the ball too, the
//      better claim wins (the lower cost each claimant has in its own view, ties: lower number),
//      which both sides compute alike from their simulations; when nobody would handle a loose
//      ball but a teammate's view assigns it to this agent, it takes it.
//      With communication on, the teammates' said intents (SayIntent, key features heard last
//      cycle) decide instead: an agent going to the ball yields to a teammate that said it handles
//      the ball, unless it is faster by claim_take_margin (a newcomer: then it says its claim,
//      TeamDecision::challenge, and goes next cycle, when both decide by the same rule) or, when both said so
//      in the same cycle, its said cost is lower (then the lower number), which both compute from the same
//      two messages; when nobody said it handles the ball although the own view's handler was believed to for
//      takeover_belief cycles, including a handler slot (in which it would have said so: a ball handler does
//      not speak in the round-robin cycle; a cycle in which another's claim stood does not count, as the
//      handler yielded to it then), the next best of the own view takes it; an agent that said it
//      handles the ball while nobody else did keeps it (the others yield to its claim) until another says it
//      takes it. Before anybody said a claim (two newcomers, a ball after our shot or clearance, an incumbent
//      that had no speaking slot yet) while teammates are heard (claims_on), the simulation decides: a
//      newcomer going to the ball yields to a teammate that goes to it or holds it in its simulated view when
//      that teammate comes first in an order both compute alike from their memories of the last team
//      assignment: holding the ball, then having handled it last cycle, then the lower number. It does so at
//      most silent_yield_max cycles in a row (if that teammate really goes, its claim is heard by then and
//      the said claims decide).
//    * Near ties on go2ball (costs within go2ball_tie_cycles + go2ball_tie_share of the least) go to last
//      cycle's ball handler, then to the lower number, in every view alike (greedy_assign_bounded).
//    * A shot's or clearance's kicker says with the kick whether its view has it chase the ball it sent
//      (claim_after_kick): a claim the others yield to next cycle, as to any other.
//    * Our restart kicker (RestartKick) is barred from the ball in every view until another
//      player touched it (rcssserver's free_kick_fault), so a teammate goes to a restart kick
//      played ahead (a kick-off or free-kick dribble) instead of the kicker and a second one; a claim
//      on the ball said by the kicker lifts its bar (its own view saw the touch this one missed). While
//      the ball is still at the kicker's foot (its compound kick) nobody takes the ball over from it.
//      The kick that leaves it (the set play's own kick, or the second of a compound one) is said
//      as a pass to the teammate its own view sends to the ball (handoff_after_kick).
//    * So are, in play_on, a shot or clearance that its kicker does not chase and a tackle (the
//      tackler is frozen for tackle_cycles), as a handoff (TeamSay::handoff): its receiver takes the
//      ball wherever it heads, where a pass's receiver goes only to a ball that heads for it.
// simulate_team() is the pure core (views in, team assignment out), so that tests can check that
// every agent given the same inputs computes the same assignment.

#include <optional>
#include <span>
#include <vector>

#include "unison/coordination/coord_params.hpp"
#include "unison/coordination/cost_model.hpp"
#include "unison/coordination/monitor.hpp"
#include "unison/coordination/situation.hpp"
#include "unison/coordination/team_assignment.hpp"
#include "unison/coordination/team_view.hpp"
#include "unison/predictor/dynamics.hpp"
#include "unison/predictor/projector.hpp"

namespace unison::coordination {

/// Why an agent took the ball over (TeamDecision::took_over; the decision log's `take:` rules).
enum class TakeOver {
  None,
  SilentHandler,  ///< the own view's handler (believed so last cycle) said no claim: the next best goes
  PassPlayed,     ///< the pass to it has been played (pass_played)
  Unhandled,      ///< nobody handles the ball in any simulated view: its own simulated part is go2ball
};

struct TeamDecision {
  Phase phase = Phase::Offense;
  TeamAssignment own;                   ///< the assignment of the agent's own view
  std::vector<Entry> team;              ///< the team assignment: own part + each teammate's simulated part
  Entry mine{};                         ///< what this agent executes
  bool yielded = false;                 ///< a teammate's better claim on the ball took it from this agent
  TakeOver took_over = TakeOver::None;  ///< it took the ball nobody else handles, and why
  bool kept = false;                    ///< it said it handles the ball, nobody else did: it keeps it
  std::optional<Unum> release_to{};     ///< it claimed the ball but can no longer play it: it says a
                                        ///  handoff to this teammate now (CoordParams::release_handoff;
                                        ///  kept: go2ball is infeasible for it now and it goes on for
                                        ///  this cycle; else it is stuck)
  bool sim_yielded = false;             ///< it yielded to a teammate that goes in the simulation, before
                                        ///  anybody said a claim (the silent-newcomer rule)
  std::optional<double> challenge{};    ///< [cycles] it is clearly faster than the claimant: say a claim
                                        ///  with this cost now (it goes next cycle, the claimant yields then)
  std::vector<Unum> claimants{};        ///< teammates whose fresh said claim on the ball counted (claims on)
  bool i_claimed = false;               ///< its own claim of last cycle stands
  int views_computed = 0;               ///< teammate views whose assignment had to be recomputed
};

/// The pass to the viewer has been played (the claim rule of the cycle after a pass): the passer
/// (`mine.partner` when its own part is receive_pass, else a teammate whose fresh said intent is a
/// pass to the viewer: its own view, seeing the ball fly, may no longer name it the receiver) said
/// last cycle that it passes to the viewer and
/// the ball moves at least claim_hold_speed towards the viewer (within pass_played_cone) and leaves
/// the passer's kickable area next step (kicked away, not held or prepared by a first kick). Then
/// the receiver goes to the ball although its view may still show the passer at it (communication
/// on only).
bool pass_played(const TeamView& own, const Entry& mine, const CostModel& m, const CoordParams& p);

/// Our restart kicker, barred in this view since its kick left it (RestartKick::Done), said last
/// cycle that it handles the ball (not a pass): its own view, in which the bar bars its claim, saw
/// another player touch the ball, which this view missed. The bar is lifted here too.
bool kicker_claims_free_ball(const Mate& kicker);

/// Whether teammate u, in the view `own` with the said claims on, said no claim on the ball while
/// another teammate's stood (a pass claim is none): u yields to that claim whatever its own view
/// says, so such a cycle is no evidence that u handles the ball unheard; it does not count towards
/// the silent takeover's belief (CoordParams::takeover_skips_yields).
bool yields_to_standing_claim(const TeamView& own, Unum u);

/// The kicker's claim on the ball it has just played away (a shot, a clearance): its cost [cycles]
/// when the own view, with the ball one step on (`kicked`: position now, velocity right after the
/// kick, KickedBall::said), assigns go2ball to the viewer; nullopt when it gives the ball to a
/// teammate. The kicker says it with the kick: without it the teammates' views tie for a long
/// ball (docs/coordination-notes.md: the kicker's claim).
std::optional<double> claim_after_kick(const TeamView& own, const BallState& kicked, double ball_decay,
                                       const CostModel& m, const FormationSet& f, const CoordParams& p);

/// Our restart kicker's handoff: the kick that ends its legal touches (rcssserver's free_kick_fault
/// bars it until another player touched the ball) gives the ball to the teammate that the own view,
/// with the ball one step on and the kicker barred, sends to it (nullopt: nobody, or more than one).
/// That kick is the second of a compound kick in play_on, or the set play's kick itself (in our
/// restart mode, a goal kick's excepted: its ball is in play only outside the penalty area).
/// The kicker says it as a pass to that teammate, which then goes to the ball (pass_played) while
/// the others yield to the pass claim (their views may not all have seen the kick).
/// In play_on the same hands off a shot or clearance that its kicker does not chase and a tackle
/// (`kicked` from ball_after_own_tackle), said as a handoff (TeamSay::handoff): the receiver goes to
/// that ball wherever it heads (pass_played without its cone; docs/coordination-notes.md: handoffs).
std::optional<Unum> handoff_after_kick(const TeamView& own, const BallState& kicked, double ball_decay,
                                       const CostModel& m, const FormationSet& f, const CoordParams& p);

/// Pure core: own view + the teammates' views (any order; a view equal to `own` except for its
/// viewer is not recomputed unless `always_recompute`).
TeamDecision simulate_team(const TeamView& own, std::span<const TeamView> mate_views, const CostModel& m,
                           const FormationSet& f, const CoordParams& p, bool always_recompute = false);

class Coordinator {
 public:
  Coordinator(const FormationSet& formations, predictor::Projector projector,
              std::optional<predictor::Dynamics> dynamics, CoordParams params = {}, StuckParams stuck = {},
              DeadParams dead = {});

  /// This cycle's team decision. `comm` false: heard key features are not used.
  TeamDecision decide(const WorldModel& wm, bool comm);
  /// claim_after_kick() on this cycle's own view (after decide()); nullopt also for our restart
  /// kicker, which may not play its ball again.
  [[nodiscard]] std::optional<double> claim_after_kick(const WorldModel& wm, const BallState& kicked) const;
  /// handoff_after_kick() on this cycle's own view when this agent is our restart kicker, or with
  /// `open_play` (a shot or clearance it does not chase, a tackle) in play_on; else nullopt.
  [[nodiscard]] std::optional<Unum> handoff_after_kick(const WorldModel& wm, const BallState& kicked,
                                                       bool open_play = false) const;
  /// After sending: the body command of this cycle (Δ's input for next cycle's stuck check).
  void note_sent(const WorldModel& wm, const std::optional<BodyCommand>& body);
  /// What this agent said at `time` (nullopt: it said nothing then; the last said intent stands
  /// until claim_max_age): its own claim, compared with the claims it hears. A pass claim never
  /// makes its receiver yield (the ball comes to it).
  void note_said(const std::optional<SayIntent>& intent, Cycle time);

  [[nodiscard]] bool stuck() const { return stuck_.stuck(); }
  [[nodiscard]] std::vector<Unum> dead() const { return dead_.dead_list(); }
  [[nodiscard]] const CoordParams& params() const { return params_; }
  [[nodiscard]] bool has_dynamics() const { return dynamics_.has_value(); }
  [[nodiscard]] const FormationSet& formations() const { return formations_; }

 private:
  /// The restart kicker's bar (Mate::restart) in the own view; `began`: play-on after our set play.
  void update_restart_kicker(const WorldModel& wm, TeamView& own, bool began);

  const FormationSet& formations_;
  predictor::Projector projector_;
  std::optional<predictor::Dynamics> dynamics_;
  CoordParams params_;
  StuckDetector stuck_;
  DeadDetector dead_;
  ViewMemory mem_{};
  TeamView last_own_{};  ///< this cycle's own view (claim_after_kick, handoff_after_kick)
  std::optional<predictor::MotionState> sent_state_{};
  double sent_effort_ = 1.0;
  std::optional<BodyCommand> sent_body_{};
  Cycle sent_time_ = -1;
  std::optional<SayIntent> said_{};
  Cycle said_time_ = -10;
  PlayMode last_mode_ = PlayMode::Null;
  Cycle mode_start_ = 0;
  int silent_yields_ = 0;  ///< TeamView::silent_yields
};

}  // namespace unison::coordination
